#!/usr/bin/env bash
# The README's second command (and CI's, .ci/run): install what is missing, then three stages
# (docs/development.md), each printed with its wall and CPU time, and a final summary line:
#   release  GCC 12 Release build in build/ and the whole test suite
#   asan     clang 14 -O2 build with ASan + UBSan in build-asan/ (libFuzzer coverage on the fuzz
#            harnesses' readers alone): the second compiler and the sanitizers in one build;
#            under it the tests of
#            BHYDRO_ASAN_TESTS (LeakSanitizer suppressions: tests/lsan.supp)
#   fuzz     the fuzz_* harnesses (built in build-asan/ by the asan stage) run BHYDRO_FUZZ_SECONDS
#            each on their seed corpus fuzz/corpus/NAME/, BHYDRO_JOBS at a time
# Environment: BHYDRO_STAGES (default "release asan fuzz", CI's run: a cold run of all three took
# 58 min on 2 idle cores in the sixth session's fresh clone, docs/development.md "Measured, sixth
# session"; "release" alone is about 19 min),
# BHYDRO_ASAN_TESTS ("all", the default: the whole suite under the sanitizers; "reduced": the
# test programs of asan_programs below, which reach the project's own memory handling),
# BHYDRO_ASAN_EXCLUDE (a ctest -E regular expression: tests of the whole suite left to the
# release stage, default none), BHYDRO_FUZZ_SECONDS (default 60), BHYDRO_JOBS (default nproc).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
stages="${BHYDRO_STAGES:-release asan fuzz}"
fuzz_seconds="${BHYDRO_FUZZ_SECONDS:-60}"
asan_tests="${BHYDRO_ASAN_TESTS:-all}"
asan_exclude="${BHYDRO_ASAN_EXCLUDE:-}"
jobs="${BHYDRO_JOBS:-$(nproc)}"
summary=()
failed=0
script_start=$SECONDS

banner() { printf '\n==== bullet-hydro CI: %s\n' "$*"; }
# children_cpu_seconds: sets cpu_now to the user + sys CPU seconds of every child this shell has
# waited for (bash's `times`, second line). Not through `$(...)`: a subshell has no children yet.
children_cpu_seconds() {
  local f; f="$(mktemp)"
  times >"$f"
  cpu_now="$(awk 'NR == 2 { s = 0; for (i = 1; i <= 2; ++i) { split($i, t, /[ms]/); s += t[1] * 60 + t[2] }
                            printf "%d\n", s }' "$f")"
  rm -f "$f"
}
# run_stage NAME COMMAND...: runs it, records "NAME ok|FAILED (N s, cpu N s)" for the summary:
# wall time and the user + sys CPU time of the stage's processes (on a loaded machine the CPU
# time, divided by the cores a step keeps busy, estimates the wall time on an idle one).
# (Each command of a stage ends in `|| return 1`: set -e does not act inside a function called
# from `||`.)
run_stage() {
  local name="$1"; shift
  local start=$SECONDS status=ok cpu_start
  children_cpu_seconds; cpu_start=$cpu_now
  "$@" || { status=FAILED; failed=1; }
  children_cpu_seconds
  local cpu=$((cpu_now - cpu_start))
  summary+=("$name $status ($((SECONDS - start)) s, cpu $cpu s)")
  banner "$name: $status in $((SECONDS - start)) s (cpu $cpu s)"
}

release_stage() {
  banner "release: GCC Release build in build/, then the whole suite"
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null || return 1
  cmake --build "$root/build" -j"$jobs" || return 1
  ctest --test-dir "$root/build" --output-on-failure -j"$jobs" --timeout 900 || return 1
}

# The reduced asan stage: the test programs that reach the project's own memory handling (mesh
# loading and checks, every database reader, the panel solver on small meshes with its
# single-precision LU, flooding, the wetted surface, hostile input, the fuzz findings), and the
# ctest names of their suites; plus PackageConsumer (the consumer built with the same flags).
asan_programs=(mesh_test hostile_input_test hostile_cli_test fuzz_regression_test isolated_read_test database_io_test
               database_import_test capytaine_import_test wamit_import_test bem_solver_test flooding_test
               wetted_surface_test hydrostatics_test)
asan_suites='^(MeshTest|HostileInputTest|HostileCliTest|FuzzRegressionTest|IsolatedReadTest|DatabaseBemio|DatabaseJson|NemohImport|WamitImport|CapytaineImport|bemSolver|FloodingTest|FloodingValidateTest|WettedSurfaceTest|HydrostaticsTest)\.|^PackageConsumer$'

asan_stage() {
  banner "asan: clang -O2 build with -fsanitize=address,undefined in build-asan/ (fuzzer coverage on the harnesses' readers), then the ${asan_tests} test set under the sanitizers"
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
        -DCMAKE_CXX_COMPILER=clang++ -DBHYDRO_FUZZ=ON -DBHYDRO_BUILD_BENCH=OFF -DBHYDRO_BUILD_PYTHON=OFF \
        "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG" >/dev/null || return 1
  # -O2, not the usual -O1 for sanitizers: the stage is bound by the panel solver's dense Eigen
  # algebra, which -O1 leaves unvectorised and un-inlined (docs/development.md, "Measured, fifth
  # session": the suite's CPU at -O1 and -O2). The sanitizers' reports are the same at both.
  # Each test gets its sanitizer options built in (tests/sanitizer_default_options.cpp).
  if [ "$asan_tests" = all ]; then
    cmake --build "$root/build-asan" -j"$jobs" || return 1
    local exclude=(); [ -n "$asan_exclude" ] && exclude=(-E "$asan_exclude")
    ctest --test-dir "$root/build-asan" --output-on-failure -j"$jobs" --timeout 2400 "${exclude[@]}" || return 1
  else
    cmake --build "$root/build-asan" -j"$jobs" --target "${asan_programs[@]}" || return 1
    ctest --test-dir "$root/build-asan" --output-on-failure -j"$jobs" --timeout 2400 -R "$asan_suites" || return 1
  fi
}

# own_sanitizer_reports LOG: the sanitizer reports of LOG whose first frame outside the sanitizer
# runtime is in bullet-hydro's sources. The HDF5 and netCDF readers run in a child process first
# (plugin/src/core/database/isolated_read.cpp): a report there is printed but is an Error to
# libFuzzer; a crash inside libhdf5 is a known third-party one (docs/development.md), a report
# whose top frame is ours is a finding.
own_sanitizer_reports() {
  awk '/runtime error:/ && /plugin\/src\// { print; next }
       /ERROR: AddressSanitizer/ { want = 1; head = $0; next }
       want && /^ *#[0-9]+ / && !/libclang_rt|compiler-rt|in __interceptor_|in __asan_|in operator new|in malloc|in calloc|in realloc|in mem(cpy|move|set|cmp)|\/include\/c\+\+\// {
         if ($0 ~ /plugin\/src\//) print head " at " $0; want = 0 }' "$1"
}

# fuzz_one HARNESS: runs one harness for fuzz_seconds on its seed corpus; its log is
# fuzz-findings/NAME.log, its report (what the stage prints) fuzz-findings/NAME.report; the exit
# status is non-zero on a finding.
fuzz_one() {
  local harness="$1" findings="$root/build-asan/fuzz-findings" status=0
  local name; name="$(basename "$harness")"
  local corpus="$root/fuzz/corpus/${name#fuzz_}" work="$root/build-asan/fuzz-corpus/${name#fuzz_}"
  local log="$findings/$name.log" report="$findings/$name.report"
  mkdir -p "$work"
  local seeds=("$work"); [ -d "$corpus" ] && seeds+=("$corpus")
  # The HDF5 and netCDF readers run in a child process (isolated_read.cpp); when the child
  # crashes inside libhdf5, AddressSanitizer symbolises its report before the child ends,
  # which took more than 10 s on a loaded machine: their limit is 30 s.
  # Their harnesses read in-process (memory_readers.h) and libhdf5 has known crashes of its own
  # on malformed files (docs/development.md): they run in libFuzzer's fork mode, which goes on
  # after a crash, and a finding is a sanitizer report whose top frame is ours (below).
  # In fork mode libFuzzer's exit status is a child's (a crash or leak of libhdf5's or netCDF's
  # own, which it went on after), so there a finding is only a report whose top frame is ours
  # (own_sanitizer_reports below); full stacks (fast_unwind_on_malloc=0) let tests/lsan.supp
  # match the libraries' known leaks, whose fast-unwound stacks stop in libnetcdf's frames.
  local timeout=10 extra=() fork_mode=0 lsan="suppressions=$root/tests/lsan.supp"
  case "$name" in
    fuzz_database_bemio|fuzz_database_capytaine)
      timeout=30; fork_mode=1; lsan="$lsan:fast_unwind_on_malloc=0"
      extra=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1) ;;
  esac
  printf -- '-- %s: %s s\n' "$name" "$fuzz_seconds" >"$report"
  # New inputs go to the work folder (the first one), never into the repository's corpus; crash
  # inputs to the findings folder (the working directory). One job each (-jobs/-workers unset).
  if ! (cd "$findings" && LSAN_OPTIONS="$lsan" "$harness" -max_total_time="$fuzz_seconds" \
          -timeout="$timeout" -rss_limit_mb=2048 -print_final_stats=1 "${extra[@]}" "${seeds[@]}" 2>"$log"); then
    [ "$fork_mode" = 1 ] || status=1
    grep -E 'ERROR: |SUMMARY: ' "$log" | head -n 20 >>"$report" || true
    [ "$fork_mode" = 1 ] || tail -n 60 "$log" >>"$report"
  fi
  if [ -n "$(own_sanitizer_reports "$log")" ]; then
    status=1
    echo "$name: a sanitizer report in bullet-hydro's code, in a child process:" >>"$report"
    own_sanitizer_reports "$log" >>"$report"
  fi
  { grep -E '^stat::number_of_executed_units|^stat::average_exec_per_sec' "$log" | tr '\n' ' ' || true; echo; } >>"$report"
  return $status
}

# The harnesses run BHYDRO_JOBS at a time (each is one process on one core), their reports
# printed in name order once all have ended.
fuzz_stage() {
  banner "fuzz: every fuzz_* harness for ${fuzz_seconds} s on its seed corpus, ${jobs} at a time (findings in build-asan/fuzz-findings/)"
  cmake --build "$root/build-asan" -j"$jobs" --target fuzz_all || return 1
  local findings="$root/build-asan/fuzz-findings" ok=0 harness pid
  mkdir -p "$findings"
  local harnesses=() pids=()
  for harness in "$root"/build-asan/fuzz/fuzz_*; do
    [ -x "$harness" ] && [ -f "$harness" ] && harnesses+=("$harness")
  done
  [ ${#harnesses[@]} -gt 0 ] || { echo "no fuzz_* harness in build-asan/fuzz/"; return 1; }
  for harness in "${harnesses[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
    fuzz_one "$harness" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || ok=1; done
  for harness in "${harnesses[@]}"; do cat "$findings/$(basename "$harness").report"; done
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
