#!/usr/bin/env bash
# tools/setup.sh on a simulated fresh machine: fake dpkg-query (one package
# missing), apt-get, sudo and id on PATH record what the script runs. As root
# it calls apt-get itself (a fresh Debian has no sudo); as a user it calls
# sudo apt-get; as a user without sudo it stops with a clear message; with
# everything installed it installs nothing.
set -euo pipefail
setup=${1:?usage: setup_test.sh PATH/TO/setup.sh}
fake=$(mktemp -d "${TEST_TMPDIR:-/tmp}/setup_test.XXXXXX")
calls=$fake/calls

write_fakes() {  # $1: uid of `id -u`; $2: a missing package or ""; $3: 1 to install sudo
  rm -rf "$fake/bin" && mkdir -p "$fake/bin" && : > "$calls"
  cat > "$fake/bin/dpkg-query" <<FAKE
#!/bin/bash
[ "\${@: -1}" = "$2" ] && exit 1
echo "install ok installed"
FAKE
  cat > "$fake/bin/apt-get" <<FAKE
#!/bin/bash
echo "apt-get \$*" >> "$calls"
FAKE
  cat > "$fake/bin/id" <<FAKE
#!/bin/bash
echo $1
FAKE
  if [ "$3" = 1 ]; then
    cat > "$fake/bin/sudo" <<FAKE
#!/bin/bash
echo "sudo \$1" >> "$calls"
exec "\$@"
FAKE
  fi
  chmod +x "$fake/bin"/*
}

# Only the fakes and the shell's basics: no real sudo, apt-get or dpkg.
run_setup() {
  local basics=$fake/basics
  mkdir -p "$basics"
  for tool in bash grep cat; do ln -sf "$(command -v $tool)" "$basics/$tool"; done
  PATH="$fake/bin:$basics" bash "$setup"
}

fail() { echo "FAIL: $*" >&2; echo "calls:" >&2; cat "$calls" >&2; exit 1; }

# Root on a fresh machine without sudo.
write_fakes 0 ompl-demos 0
out=$(run_setup 2>&1) || fail "as root: exit $? ($out)"
grep -qx "apt-get update -q" "$calls" || fail "as root: no apt-get update"
grep -qx "apt-get install -y -q --no-install-recommends ompl-demos" "$calls" ||
  fail "as root: did not install exactly the missing package"
grep -q sudo "$calls" && fail "as root: called sudo"

# A user with sudo.
write_fakes 1000 ompl-demos 1
out=$(run_setup 2>&1) || fail "as a user: exit $? ($out)"
[ "$(grep -c '^sudo apt-get' "$calls")" = 2 ] || fail "as a user: apt-get not run through sudo"
grep -qx "apt-get install -y -q --no-install-recommends ompl-demos" "$calls" ||
  fail "as a user: did not install the missing package"

# A user without sudo: a clear error, nothing run.
write_fakes 1000 ompl-demos 0
if out=$(run_setup 2>&1); then fail "as a user without sudo: succeeded"; fi
echo "$out" | grep -q "needs root; run as root or install sudo" || fail "no clear message: $out"
[ ! -s "$calls" ] || fail "as a user without sudo: ran something"

# Everything installed: nothing to do.
write_fakes 0 "" 0
out=$(run_setup 2>&1) || fail "all installed: exit $?"
echo "$out" | grep -q "packages are installed" || fail "all installed: $out"
[ ! -s "$calls" ] || fail "all installed: ran apt-get"
echo "PASS"
