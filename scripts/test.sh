#!/usr/bin/env bash
# The README's second command (and CI's, .ci/run): install what is missing, then three stages
# (docs/development.md), each printed with its duration, and a final summary line:
#   release  GCC Release build in build/ and the whole test suite
#   asan     clang build with ASan + UBSan (and libFuzzer coverage) in build-asan/, the whole
#            suite under it (LeakSanitizer suppressions: tests/lsan.supp)
#   fuzz     the fuzz_* harnesses (built in build-asan/ too) run BHYDRO_FUZZ_SECONDS each on
#            their seed corpus fuzz/corpus/NAME/
# Environment: BHYDRO_STAGES (default "release": the asan and fuzz stages have not yet run green
# end to end on this 2-core machine, see docs/development.md), BHYDRO_FUZZ_SECONDS (default 60),
# BHYDRO_JOBS (default nproc).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
stages="${BHYDRO_STAGES:-release}"
fuzz_seconds="${BHYDRO_FUZZ_SECONDS:-60}"
jobs="${BHYDRO_JOBS:-$(nproc)}"
summary=()
failed=0
script_start=$SECONDS

banner() { printf '\n==== bullet-hydro CI: %s\n' "$*"; }
# run_stage NAME COMMAND...: runs it, records "NAME ok|FAILED (N s)" for the summary.
# (Each command of a stage ends in `|| return 1`: set -e does not act inside a function called
# from `||`.)
run_stage() {
  local name="$1"; shift
  local start=$SECONDS status=ok
  "$@" || { status=FAILED; failed=1; }
  summary+=("$name $status ($((SECONDS - start)) s)")
  banner "$name: $status in $((SECONDS - start)) s"
}

release_stage() {
  banner "release: GCC Release build in build/, then the whole suite"
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null || return 1
  cmake --build "$root/build" -j"$jobs" || return 1
  ctest --test-dir "$root/build" --output-on-failure -j"$jobs" --timeout 900 || return 1
}

asan_stage() {
  banner "asan: clang -O1 build with -fsanitize=address,undefined (+ fuzzer coverage) in build-asan/, then the whole suite under the sanitizers"
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
        -DCMAKE_CXX_COMPILER=clang++ -DBHYDRO_FUZZ=ON -DBHYDRO_BUILD_BENCH=OFF -DBHYDRO_BUILD_PYTHON=OFF \
        "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG" >/dev/null || return 1
  cmake --build "$root/build-asan" -j"$jobs" || return 1
  # Each test gets UBSAN_OPTIONS/ASAN_OPTIONS/LSAN_OPTIONS from tests/CMakeLists.txt.
  ctest --test-dir "$root/build-asan" --output-on-failure -j"$jobs" --timeout 2400 || return 1
}

fuzz_stage() {
  banner "fuzz: every fuzz_* harness for ${fuzz_seconds} s on its seed corpus (findings in build-asan/fuzz-findings/)"
  cmake --build "$root/build-asan" -j"$jobs" --target fuzz_all || return 1
  local findings="$root/build-asan/fuzz-findings" ok=0
  mkdir -p "$findings"
  for harness in "$root"/build-asan/fuzz/fuzz_*; do
    [ -x "$harness" ] || continue
    local name; name="$(basename "$harness")"
    local corpus="$root/fuzz/corpus/${name#fuzz_}" work="$root/build-asan/fuzz-corpus/${name#fuzz_}"
    mkdir -p "$work"
    local seeds=("$work"); [ -d "$corpus" ] && seeds+=("$corpus")
    printf -- '-- %s: %s s\n' "$name" "$fuzz_seconds"
    # New inputs go to the work folder (the first one), never into the repository's corpus.
    if ! (cd "$findings" && LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" "$harness" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
            -print_final_stats=1 "${seeds[@]}" 2>"$findings/$name.log"); then
      ok=1
      tail -n 60 "$findings/$name.log"
    fi
    grep -E '^stat::number_of_executed_units|^stat::average_exec_per_sec' "$findings/$name.log" | tr '\n' ' ' || true
    echo
  done
  return $ok
}

"$root/scripts/install-deps.sh"
for stage in $stages; do
  case "$stage" in
    release) run_stage release release_stage ;;
    asan) run_stage asan asan_stage ;;
    fuzz) run_stage fuzz fuzz_stage ;;
    *) echo "bullet-hydro CI: unknown stage '$stage' (release, asan, fuzz)" >&2; exit 2 ;;
  esac
done
banner "summary: ${summary[*]}; total $((SECONDS - script_start)) s"
exit $failed
