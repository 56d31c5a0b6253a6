#!/usr/bin/env bash
# Builds the vamrmp wheel offline, exactly as README.md says
# (`python3 -m build --wheel --no-isolation`, with the Bazel-built extension),
# installs it with pip into a fresh venv (--system-site-packages: numpy from
# Debian) and runs the README example with the venv's interpreter, from a
# directory where no source tree can be imported by accident.
set -euo pipefail

PY=/usr/bin/python3
RUNFILES="${TEST_SRCDIR}/${TEST_WORKSPACE}"
WORK="${TEST_TMPDIR}/wheel"
rm -rf "$WORK" && mkdir -p "$WORK/src/vamrmp" "$WORK/dist" "$WORK/run"

# setuptools writes build/ and *.egg-info next to the sources: use a copy.
cp "$RUNFILES/python/pyproject.toml" "$RUNFILES/python/setup.py" "$RUNFILES/python/README.md" \
  "$WORK/src/"
cp "$RUNFILES/python/vamrmp/__init__.py" "$WORK/src/vamrmp/"
export VAMRMP_EXTENSION="$RUNFILES/python/vamrmp/_vamrmp.so"

(cd "$WORK/src" && "$PY" -m build --wheel --no-isolation --outdir "$WORK/dist") >"$WORK/build.log" 2>&1 ||
  { cat "$WORK/build.log"; echo "FAIL: python3 -m build"; exit 1; }
wheels=("$WORK"/dist/vamrmp-*-cp311-cp311-linux_x86_64.whl)
[ -f "${wheels[0]}" ] || { ls -l "$WORK/dist"; echo "FAIL: no platform wheel built"; exit 1; }
"$PY" -m zipfile -l "${wheels[0]}" | grep -q "vamrmp/_vamrmp.so" ||
  { echo "FAIL: the wheel lacks vamrmp/_vamrmp.so"; exit 1; }

"$PY" -m venv --system-site-packages "$WORK/venv"
"$WORK/venv/bin/pip" install --no-index --quiet "${wheels[0]}"

# The example block of README.md, run by the installed package.
"$PY" - "$RUNFILES/README.md" >"$WORK/run/example.py" <<'PYEOF'
import re, sys
text = open(sys.argv[1]).read()
print(re.search(r"<!-- python-example -->\n```python\n(.*?)```", text, re.DOTALL).group(1))
PYEOF
cd "$WORK/run"
where=$("$WORK/venv/bin/python" -c "import vamrmp; print(vamrmp.__file__)")
case "$where" in
  "$WORK/venv/"*) ;;
  *) echo "FAIL: vamrmp imported from $where, not from the venv"; exit 1 ;;
esac
"$WORK/venv/bin/python" example.py
echo "PASS: wheel ${wheels[0]##*/} installs into a venv and runs the README example"
