#!/usr/bin/env bash
# Installs the build tree into a scratch prefix and builds and runs tests/consumer against it.
set -euo pipefail
build=$1
src=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
prefix=$build/_install
rm -rf "$prefix" "$build/_consumer"
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$src" -B "$build/_consumer" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/_consumer" -j 2 >/dev/null
"$build/_consumer/consumer"
