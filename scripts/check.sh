#!/usr/bin/env bash
# The checks beyond the default tests, each in a build folder of its own:
#   scripts/check.sh asan   the unit and CLI tests under AddressSanitizer + UndefinedBehaviorSanitizer,
#                           built with clang and libFuzzer's coverage, with the fuzz targets, and
#                           with shared libraries (-DBUILD_SHARED_LIBS=ON): every library must
#                           link what it uses itself
#   scripts/check.sh tsan   the library tests that run on several threads under ThreadSanitizer
#                           (the graph fusion, the Monte Carlo runner, the campaign's chunks)
#   scripts/check.sh fuzz   every fuzz target for FUZZ_SECONDS (default 30) with clang's libFuzzer,
#                           two at a time, in the asan stage's build (built there if absent)
#   scripts/check.sh shared the libraries and the tool built shared (-DBUILD_SHARED_LIBS=ON), installed,
#                           and the install tests: the consumers and the installed radreg against
#                           them. Not in the CI: the asan stage checks the shared libraries'
#                           linkage and the default build's tests install the static package; this
#                           one adds the shared package's install, for a release
# Run scripts/setup.sh first (it installs the compilers and libraries). Exit status: 0 when clean.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
what=${1:-}
jobs=$(nproc)
# -O1 and line tables only (-g1): enough for the sanitizers' symbolised stacks, at a quarter
# less compile time than -O2 (measured on a test file under ASan: 9.0 s against 11.9 s).
common=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
        -DRADREG_WERROR=OFF -DRADREG_BUILD_BENCH=OFF)
# What only checks linkage and packaging needs no debug information.
plain=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g0 -DNDEBUG"
       -DRADREG_WERROR=OFF -DRADREG_BUILD_BENCH=OFF)
fuzzers=(scenario reports state asterix runs capture udp columns)
# The executables of the tests labelled unit or cli (what asan runs), the tool, the fuzz
# targets' regression runners and the fuzz targets: nothing the two stages do not run is built.
asan_targets() {
  sed -n 's/^ *radreg_test(\([a-z_]*\) \(unit\|cli\).*/\1/p' "$here/tests/CMakeLists.txt"
  echo radreg
  for f in "${fuzzers[@]}"; do echo "fuzz_${f}_regressions"; echo "fuzz_$f"; done
}
# One clang build serves the sanitized tests and the fuzz targets: its libraries carry ASan,
# UBSan and libFuzzer's coverage (-DRADREG_FUZZ=ON), so they are compiled once for both. They
# are shared libraries, so that the same build checks what a shared build needs (a library
# that uses another's symbols without linking it fails here) at no extra compile.
buildAsan() {
  dir=$here/build-asan
  CC=clang CXX=clang++ configure "$dir" -DRADREG_FUZZ=ON -DBUILD_SHARED_LIBS=ON \
    -DRADREG_FUZZ_SECONDS="${FUZZ_SECONDS:-30}"
  mapfile -t targets < <(asan_targets)
  cmake --build "$dir" -j "$jobs" --target "${targets[@]}" 2>&1 | grep -E " error|Error" || true
}

# Ninja, so that the targets named on one command line build side by side (make builds them one
# after the other, leaving a core idle for every single-file test); a folder configured before
# keeps its generator.
generatorFor() {  # folder
  [ -f "$1/CMakeCache.txt" ] || echo "-GNinja"
}
configure() {  # folder, extra cmake arguments...
  local dir=$1
  shift
  cmake -S "$here" -B "$dir" $(generatorFor "$dir") "${common[@]}" "$@" >/dev/null
}
configurePlain() {  # the same, without debug information
  local dir=$1
  shift
  cmake -S "$here" -B "$dir" $(generatorFor "$dir") "${plain[@]}" "$@" >/dev/null
}

# The 64-radar CLI run for one and two threads: 89 s under ASan and 173 s under TSan, on code
# the library tests cover under both; it runs in the default build.
slow="SixtyFourRadarNetwork"
# Under ASan also the slowest CLI test (69 s on 2 cores): Monte Carlo studies with the dynamic
# estimator and the ASKF, whose engines the unit tests (DynamicEstimator.*, AskfEstimator.*)
# and whose CLI path Cli.TimeOffsetsAreEstimatedByTheDynamicEstimator... run under ASan; it
# runs in the default build. It keeps the CI under its 40-minute budget (docs/performance.md).
# Also, for the same budget, CLI tests whose paths other CLI tests take under ASan: the paper's
# tables (57 s; the campaign it runs: Cli.ACampaignsReportsAreThoseOfRunInTheOrderGiven), run's
# JSON on one and two threads (50 s; run's path: Cli.PlainWordsSayWhatWasEstimatedAndHowGood,
# its threads, the Monte Carlo runner's: MonteCarlo.SameNumbersForOneAndTwoThreads under TSan),
# simulate-then-register (43 s; Cli.AResumeWithTextLabelsEqualsTheWholeRun
# and Cli.RegisterSavesItsStateAndAResumedRunEqualsTheWholeRun), and serve at the recording's own
# rate (26 s, mostly waiting; its data path at 100x: Serve.ALoopbackReplayAt100x...).
asan_slow="$slow|Cli.DynamicAndAskfEstimators|Cli.PaperWritesTablesAndSeries"
asan_slow="$asan_slow|Cli.JsonHasTheDocumentedFields|Cli.SimulateThenRegisterGivesTheEstimatesOfOneRun"
asan_slow="$asan_slow|Serve.AtTheRecordingsOwnRate"
# And the diverged register run (73 s under ASan: three dynamic registrations of a manoeuvring
# scenario): the divergence guard runs under ASan in PseudoDivergence.* and
# DynamicEstimator.ConsistencyTestFlagsATurnTheModelDoesNotKnow, register's document in every
# other Cli register test; the test itself runs in the default build.
asan_slow="$asan_slow|Cli.ADivergedEstimateIsReportedWithItsReasonAndNotApplied"

case $what in
  asan)
    buildAsan
    # halt_on_error: a report fails the test instead of scrolling past.
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir "$dir" -L "unit|cli" -j "$jobs" --output-on-failure -E "$asan_slow"
    ;;
  tsan)
    dir=$here/build-tsan
    configure "$dir" -DRADREG_SANITIZE=thread
    # The library tests that run on two threads. Not the tool and its CLI tests: they add the
    # tool's, the service's and the report's builds (2 of this stage's 7 minutes, measured) for
    # one test (the paper scenario on one and two threads) whose threads are the Monte Carlo
    # runner's, which MonteCarlo.SameNumbersForOneAndTwoThreads runs here (docs/performance.md).
    cmake --build "$dir" -j "$jobs" --target graph_fusion_test monte_carlo_test campaign_test \
      2>&1 | grep -E "error|Error" || true
    # oneTBB's library is not instrumented; its suppressions file names what TSan cannot see.
    # The longest history (history_size=7): a report whose earlier access's stack cannot be
    # restored matches no suppression (seen once: TBB header code on a worker reading a task
    # context on the stack of the thread that waited for it).
    TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 history_size=7 suppressions=$here/tests/tsan.supp" \
      ctest --test-dir "$dir" -j "$jobs" --output-on-failure \
      -R "GraphFusion|TbbParallel|OneAndTwoThreads|Campaign\.Chunks" -E "$slow"
    ;;
  fuzz)
    buildAsan  # a no-op after the asan stage
    status=0
    ctest --test-dir "$dir" -L fuzz -j "$jobs" --output-on-failure || status=$?
    find "$dir/tests/fuzz" -maxdepth 1 -name 'crash_*' -print | sed 's/^/check: found /'
    exit $status
    ;;
  shared)
    dir=$here/build-shared
    # Without the Python module, which links the static libraries in the default build.
    configurePlain "$dir" -DBUILD_SHARED_LIBS=ON -DRADREG_PYTHON=OFF
    # The tool depends on every installed library: what the install step needs, without the
    # tests' build (the unit tests of the same sources run in the default and asan builds).
    cmake --build "$dir" -j "$jobs" --target radreg 2>&1 | grep -E "error|Error" || true
    ctest --test-dir "$dir" -L install --output-on-failure
    ;;
  *)
    echo "usage: scripts/check.sh asan|tsan|fuzz|shared" >&2
    exit 2
    ;;
esac
