#!/usr/bin/env bash
# Installs every Debian package VA-MRMP needs to build, test and run.
# Idempotent: packages already present are left alone. Run it as root, or as
# a user with sudo (it calls sudo for apt-get itself):   tools/setup.sh
set -euo pipefail

PACKAGES=(
  bazel-bootstrap   # Bazel 4.2.3, the build system (WORKSPACE mode)
  g++               # the C++17 compiler Bazel's auto-configured toolchain uses
  python3-dev       # the vamrmp Python module (//python): CPython headers
  pybind11-dev      # ... its C++ bindings
  python3-numpy     # ... its arrays
  python3-build     # ... its wheel (python3 -m build --wheel --no-isolation)
  python3-setuptools
  python3-wheel
  python3-venv      # ... installing the wheel into a virtual environment
  libhwy-dev        # Highway: portable SIMD with runtime dispatch
  libeigen3-dev     # Eigen: reference transforms in tests, FCL's math
  libabsl-dev       # Abseil: flags, status, strings, time
  libgtest-dev      # GoogleTest (and googlemock)
  libbenchmark-dev  # Google Benchmark
  libfcl-dev        # FCL 0.7: the mesh collision baseline
  libassimp-dev     # Assimp: reads the STL/OBJ/DAE collision meshes of URDFs
  libccd-dev        # libccd: FCL's GJK/EPA
  liboctomap-dev    # octomap: FCL's headers include it
  libompl-dev       # OMPL 1.5: its planners on our primitives (planners/ompl)
  libnanoflann-dev  # nanoflann: kd-trees, measured against our nearest-neighbour scan
  ompl-demos        # ompl_benchmark_statistics: OMPL benchmark logs -> Planner Arena (SQLite)
  libyaml-cpp-dev   # yaml-cpp: MoveIt / MotionBenchMaker problem files
  liburdfdom-dev    # urdfdom: robot descriptions (URDF) loaded at run time
  libtinyxml2-dev   # TinyXML-2: SRDF files (disabled collision pairs, groups)
  python3-matplotlib  # experiments/plots.py: the paper's figures
  chromium          # the viewer's browser tests (//viewer:browser_test): headless, software WebGL
  python3-pil       # ... reading its screenshots
)

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  cat >&2 <<MSG
tools/setup.sh: this system has no apt/dpkg. VA-MRMP's setup script targets
Debian 12 (bookworm). Install these packages (or their equivalents) by hand:
  ${PACKAGES[*]}
then, if they live outside /usr, pass their prefix to
vamrmp_dependencies(system_prefix = ...) in WORKSPACE.
MSG
  exit 1
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "tools/setup.sh: all ${#PACKAGES[@]} packages are installed."
  exit 0
fi

SUDO=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=(sudo)
  else
    echo "tools/setup.sh: installing ${missing[*]} needs root; run as root or install sudo." >&2
    exit 1
  fi
fi

echo "tools/setup.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -q
"${SUDO[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "tools/setup.sh: done."
