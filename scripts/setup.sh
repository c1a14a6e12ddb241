#!/usr/bin/env bash
# Sets radreg up on a fresh Debian machine: installs the Debian packages it needs, builds it
# with its tests and benchmarks, installs it into a prefix (default /usr/local, or --prefix DIR:
# the radreg tool, the C++ package and the Python module `radreg`), and (unless --no-run) runs
# the main job on the shipped default scenario. Used by the README's first command and by
# .ci/run.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RADREG_BUILD_DIR:-$here/build}
run=1
prefix=/usr/local
while [ $# -gt 0 ]; do
  case $1 in
    --no-run) run=0 ;;
    --prefix)
      [ $# -ge 2 ] || { echo "setup.sh: --prefix needs a folder" >&2; exit 2; }
      prefix=$2
      shift
      ;;
    -h|--help) echo "usage: scripts/setup.sh [--no-run] [--prefix DIR]"; exit 0 ;;
    *) echo "setup.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done

packages=(
  cmake g++ make ninja-build pkg-config
  libeigen3-dev libtbb-dev libboost-dev libboost-graph-dev libspdlog-dev libfmt-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libgeographiclib-dev libpcap-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin  # radreg campaign over MPI (mpirun -np P); built without it otherwise
  python3 python3-matplotlib
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
  chromium  # the dashboard's browser test (headless)
  clang libclang-rt-14-dev  # scripts/check.sh: libFuzzer targets and clang's sanitizer runtimes
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

echo "setup: building in $build"
# Ninja builds independent targets side by side (make builds the targets of one command line
# one after the other); a folder configured before keeps its generator.
generator=()
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" 2>&1 | grep -E "error|warning|Error" || true
test -x "$build/cli/radreg" || { echo "setup: the build failed; rerun: cmake --build $build" >&2; exit 1; }

# The install: root's where the prefix is not the user's to write.
sudo_install=""
if [ "$(id -u)" -ne 0 ] && ! { mkdir -p "$prefix" 2>/dev/null && [ -w "$prefix" ]; }; then
  sudo_install="sudo"
fi
$sudo_install cmake --install "$build" --prefix "$prefix" >/dev/null
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
echo "setup: installed into $prefix: $prefix/bin/radreg${python:+, and the Python module for $python (import radreg)}"

if [ $run -eq 1 ]; then
  scenario=$here/scenarios/paper-4.2-L5km.yaml
  echo "setup: done. Running: $build/cli/radreg run $scenario --runs 200"
  echo
  "$build/cli/radreg" run "$scenario" --runs 200
fi
