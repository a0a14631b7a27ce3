#!/usr/bin/env bash
# The fuzz targets of fuzz/ (docs/fuzzing.md), built with clang-14 under
# ASan and UBSan into build-fuzz/.
#
# Usage: scripts/fuzz.sh [run] [SECONDS]  the campaign: each target in turn for SECONDS
#                                         (default 1800), going on past crashes, hangs
#                                         and out-of-memory inputs, which are kept under
#                                         build-fuzz/campaign/artifacts/ for triage
#        scripts/fuzz.sh ci [SECONDS]     each target for SECONDS (default 45), stopping
#                                         at the first failure: exit 1, the input kept
#        scripts/fuzz.sh coverage         replay the corpus with clang's source-based
#                                         coverage (build-fuzz-cov/) and report the lines
#                                         of src/scene, src/curve, src/sampling reached
#        scripts/fuzz.sh merge            minimise build-fuzz/campaign/corpus/ into fuzz/corpus/
#
# Work goes to build-fuzz/campaign/ ($SWEPT_FUZZ_OUT): corpus/TARGET/ (what the
# fuzzer found), seeds/ (examples/*.swp, fuzz/seeds/*.swp, the course's files from
# ../shared/reference/mit6837 or $SWEPT_REFERENCE_DIR, tests/regressions/),
# artifacts/, logs/. The fuzzers run one at a time under nice -n 10 ($SWEPT_FUZZ_NICE), with
# -rss_limit_mb=2048, inputs of at most 4 KiB and a time limit per input.
# $SWEPT_FUZZ_TARGETS (words) picks the targets; default: all of them.
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-run}"
case "$mode" in
  run | ci | coverage | merge) shift || true ;;
  [0-9]*) mode=run ;;
  *) echo "usage: scripts/fuzz.sh [run|ci|coverage|merge] [SECONDS]" >&2; exit 2 ;;
esac
if [ "$mode" = ci ]; then seconds="${1:-45}"; else seconds="${1:-1800}"; fi

read -r -a targets <<< "${SWEPT_FUZZ_TARGETS:-fuzz_swp_parse fuzz_swp_build}"
out="${SWEPT_FUZZ_OUT:-build-fuzz/campaign}"
reference="${SWEPT_REFERENCE_DIR:-$(cd .. && pwd)/shared/reference/mit6837}"
jobs="${SWEPT_FUZZ_JOBS:-2}"
cxx="${SWEPT_FUZZ_CXX:-clang++-14}"
niceness="${SWEPT_FUZZ_NICE:-10}"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# configure DIR [CMAKE ARGS]: a clang build of the fuzz targets and nothing
# else, optimised but with the assertions kept (no -DNDEBUG): a broken
# invariant is a finding where it breaks, not a crash somewhere later.
configure() {
  local dir="$1"
  shift
  cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2" \
    -DSWEPT_FUZZ=ON -DSWEPT_WERROR=ON \
    -DSWEPT_BUILD_TESTS=OFF -DSWEPT_BUILD_BENCH=OFF -DSWEPT_BUILD_EXAMPLES=OFF -DSWEPT_BUILD_RENDER=OFF \
    -DSWEPT_BUILD_VIEWER=OFF -DSWEPT_INSTALL=OFF "${launcher[@]}" "$@" > /dev/null
  cmake --build "$dir" -j"$jobs" --target "${targets[@]}"
}

# The seed inputs, one folder: examples, the course's files, regressions
# (without the Pending ones, which fail until their fix is in: every session
# would stop at them).
gatherSeeds() {
  rm -rf "$out/seeds"
  mkdir -p "$out/seeds"
  cp examples/*.swp "$out/seeds/"
  cp fuzz/seeds/*.swp "$out/seeds/"
  if [ -d "$reference" ]; then
    find "$reference" -name '*.swp' | while read -r f; do
      local rel="${f#"$reference"/}"
      cp "$f" "$out/seeds/mit6837-${rel//\//-}"
    done
  else
    echo "fuzz: no course files at $reference (set SWEPT_REFERENCE_DIR): seeding from examples/ only" >&2
  fi
  for f in tests/regressions/*.swp; do
    [ -e "$f" ] || continue
    if grep -q '^# Pending:' "$f"; then continue; fi
    cp "$f" "$out/seeds/regression-$(basename "$f")"
  done
}

# Seconds per input before it counts as a hang.
timeoutOf() { [ "$1" = fuzz_swp_build ] && echo 10 || echo 5; }

# Executions and seconds of all sessions in a log, and what they found.
summarize() {
  local log="$1"
  awk '/^stat::number_of_executed_units:/ { runs += $2 } /^stat::peak_rss_mb:/ { if ($2 > rss) rss = $2 }
       /^fuzz: session/ { sessions++ } END { printf "  %d executions in %d sessions, peak RSS %d MB\n", runs, sessions, rss }' "$log"
}

case "$mode" in
  run | ci)
    configure build-fuzz
    gatherSeeds
    mkdir -p "$out/artifacts" "$out/logs"
    status=0
    for t in "${targets[@]}"; do
      mkdir -p "$out/corpus/$t" "fuzz/corpus/$t"
      flags=(-dict=fuzz/swp.dict -max_len=4096 -timeout="$(timeoutOf "$t")" -rss_limit_mb=2048
        -print_final_stats=1 -artifact_prefix="$out/artifacts/$t-")
      log="$out/logs/$t.log"
      : > "$log"
      echo "fuzz: $t for ${seconds}s (log $log)"
      start=$(date +%s)
      deadline=$((start + seconds))
      # Sessions until the time is up: the campaign starts a new one after
      # each failure (whose input libFuzzer keeps under artifacts/), ci
      # stops at the first.
      while [ "$(date +%s)" -lt "$deadline" ]; do
        echo "fuzz: session at $(date -u +%T), $((deadline - $(date +%s))) s left" >> "$log"
        if nice -n "$niceness" "build-fuzz/fuzz/$t" "${flags[@]}" -max_total_time=$((deadline - $(date +%s))) \
          "$out/corpus/$t" "fuzz/corpus/$t" "$out/seeds" >> "$log" 2>&1; then
          break
        fi
        status=1
        echo "fuzz: $t failed:" >&2
        grep -E '^(==[0-9]+== ?ERROR|fuzz_swp|SUMMARY|artifact_prefix|Test unit written|MS:)' "$log" | tail -6 >&2 || true
        [ "$mode" = ci ] && break
      done
      echo "  $(($(date +%s) - start)) s"
      summarize "$log"
    done
    if [ "$mode" = run ]; then
      echo "fuzz: artifacts (reproduce with build-fuzz/fuzz/TARGET FILE):"
      ls -1 "$out/artifacts" 2> /dev/null | sed 's/^/  /' || true
    fi
    exit "$status"
    ;;
  coverage)
    configure build-fuzz-cov -DSWEPT_FUZZ_COVERAGE=ON
    rm -rf "$out/coverage"
    mkdir -p "$out/coverage"
    objects=()
    for t in "${targets[@]}"; do
      # -runs=0: run every input of the folders once, fuzz nothing.
      LLVM_PROFILE_FILE="$out/coverage/$t-%p.profraw" "build-fuzz-cov/fuzz/$t" -runs=0 -max_len=4096 \
        "$out/corpus/$t" "fuzz/corpus/$t" > "$out/coverage/$t.log" 2>&1 || true
      objects+=(-object "build-fuzz-cov/fuzz/$t")
    done
    llvm-profdata-14 merge -sparse "$out"/coverage/*.profraw -o "$out/coverage/all.profdata"
    llvm-cov-14 report "${objects[@]:1}" -instr-profile="$out/coverage/all.profdata" src/scene src/curve src/sampling \
      | tee "$out/coverage/report.txt"
    # Lines per folder (columns 8 and 9 of the report: lines, missed lines);
    # llvm-cov names the files with or without the leading src/.
    awk '{ f = $1; sub(/^src\//, "", f) }
         f ~ /^(scene|curve|sampling)\// { split(f, p, "/"); lines[p[1]] += $8; missed[p[1]] += $9 }
         END { for (f in lines) printf "line coverage of src/%s: %d of %d lines, %.1f %%\n", f, lines[f] - missed[f], lines[f], 100 * (lines[f] - missed[f]) / lines[f] }' \
      "$out/coverage/report.txt" | sort
    ;;
  merge)
    configure build-fuzz
    for t in "${targets[@]}"; do
      mkdir -p "fuzz/corpus/$t"
      nice -n "$niceness" "build-fuzz/fuzz/$t" -merge=1 -max_len=4096 -timeout="$(timeoutOf "$t")" -rss_limit_mb=2048 \
        "fuzz/corpus/$t" "$out/corpus/$t" > "$out/logs/$t-merge.log" 2>&1
      # The course's files carry no licence to copy them: they are read from
      # beside the checkout, and no input that holds one of their lines (of
      # 16 characters or more) is kept in the tree.
      if [ -d "$reference" ]; then
        find "$reference" -name '*.swp' -exec cat {} + | tr -d '\r' | awk 'length($0) >= 16' | sort -u \
          > "$out/course-lines.txt"
        for f in "fuzz/corpus/$t"/*; do
          if tr -d '\r' < "$f" | awk 'length($0) >= 16' | grep -qxFf "$out/course-lines.txt"; then rm -f "$f"; fi
        done
      fi
      echo "fuzz/corpus/$t: $(ls "fuzz/corpus/$t" | wc -l) inputs, $(du -sk "fuzz/corpus/$t" | cut -f1) KiB"
    done
    ;;
esac
