#!/usr/bin/env bash
# Runs the whole test suite: a release build with warnings as errors, then
# the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer,
# then each fuzz target for a bounded time (docs/fuzzing.md).
# The conformance tests need the course's reference data: by default
# ../shared/reference/mit6837 beside the checkout, or $SWEPT_REFERENCE_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/setup.sh
jobs="$(nproc)"

reference="${SWEPT_REFERENCE_DIR:-$(cd .. && pwd)/shared/reference/mit6837}"
if [ ! -f "$reference/README.md" ]; then
  echo "test: no reference data at $reference: the conformance tests will be skipped" \
       "(set SWEPT_REFERENCE_DIR)" >&2
fi

# The renderer's tests must run, not skip: EGL on surfaceless Mesa needs no
# display and no GPU.
export SWEPT_REQUIRE_GL=1
# The interoperability tests (tests/interop/, node) must run, not skip.
export SWEPT_REQUIRE_INTEROP=1

# Formatting against the committed .clang-format.
git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run --Werror

ctest --test-dir build --output-on-failure -j"$jobs"

# The sanitizer build keeps the assertions (no -DNDEBUG): an invariant
# that breaks there stops the test at the break, not at a later crash.
# -O1 -g1: the sanitizers' own recommended level, and line tables for their
# stack traces without the full debug information; together they compile
# in less than half the time of -O2 -g, which was most of this script's.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DSWEPT_SANITIZE=ON -DSWEPT_WERROR=ON -DSWEPT_REQUIRE_GL=ON -DSWEPT_REQUIRE_ORACLES=ON \
  -DSWEPT_BUILD_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3 -DSWEPT_BUILD_BENCH=OFF > /dev/null
cmake --build build-asan -j"$jobs"
# The interoperability tests read files with node's programs: they run in
# the release build only (label interop), since they check the files, not
# swept's memory.
# Leaks inside the test-only readers (lib3mf's, OpenCASCADE's) are
# suppressed by tests/lsan.supp; swept's own are not. The Python tests run
# here too, the sanitizers' runtime preloaded into the interpreter (label
# python, tests/CMakeLists.txt).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0" \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE interop

# A bounded fuzz step: a clang-14 build of fuzz/ in build-fuzz/, each target
# for 45 seconds from the seeds (examples, the course's files, the
# regressions) and the committed corpus; the first crash, hang or NaN-oracle
# hit fails the run and its input is kept under build-fuzz/campaign/artifacts/.
SWEPT_FUZZ_JOBS="$jobs" ./scripts/fuzz.sh ci 45
