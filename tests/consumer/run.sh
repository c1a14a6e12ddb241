#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, then builds and runs against it: tests/consumer
# (every component), tests/consumer_engine (the engine component alone, configured with
# oneTBB and yaml-cpp unfindable) and the embedding example, examples/embed; then the installed
# Python module and the installed radreg on an installed scenario.
set -euo pipefail
build=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prefix=$build/_install
rm -rf "$prefix" "$build/_consumer" "$build/_consumer_engine" "$build/_embed"
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$here/consumer" -B "$build/_consumer" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/_consumer" -j 2 >/dev/null
"$build/_consumer/consumer"
cmake -S "$here/consumer_engine" -B "$build/_consumer_engine" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON >/dev/null
cmake --build "$build/_consumer_engine" -j 2 >/dev/null
"$build/_consumer_engine/engine_consumer"
cmake -S "$here/../examples/embed" -B "$build/_embed" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/_embed" -j 2 >/dev/null
"$build/_embed/embed"
# The installed Python module, from another folder, found by its install folder alone.
site=$(sed -n 's/^RADREG_PYTHON_INSTALL_DIR:[A-Z]*=//p' "$build/CMakeCache.txt")
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
if [[ -n $site && -n $python && -d $prefix/$site/radreg ]]; then
  (cd / && PYTHONPATH="$prefix/$site" "$python" -c "
import radreg, sys
assert radreg.__file__.startswith('$prefix/'), radreg.__file__
doc = radreg.bound('$prefix/share/radreg/scenarios/paper-4.2-L1km.yaml')
print('installed Python module', radreg.__version__, ':', len(doc['radars']), 'radars bound')")
fi
if [[ -x $prefix/bin/radreg ]]; then
  "$prefix/bin/radreg" run "$prefix/share/radreg/scenarios/paper-4.2-L1km.yaml" --runs 2 >/dev/null
  echo "installed radreg: ran paper-4.2-L1km"
fi
