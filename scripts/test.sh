#!/usr/bin/env bash
# The README's second command (and CI's, .ci/run): install what is missing, then three stages
# (docs/development.md), each printed with its duration, and a final summary line:
#   release  GCC Release build in build/ and the whole test suite
#   asan     clang build with ASan + UBSan (and libFuzzer coverage) in build-asan/, and under it
#            the tests of BHYDRO_ASAN_TESTS (LeakSanitizer suppressions: tests/lsan.supp)
#   fuzz     the fuzz_* harnesses (built in build-asan/ too) run BHYDRO_FUZZ_SECONDS each on
#            their seed corpus fuzz/corpus/NAME/
# Environment: BHYDRO_STAGES (default "release": the asan and fuzz stages have not yet run green
# end to end on this 2-core machine, see docs/development.md), BHYDRO_ASAN_TESTS ("reduced", the
# default: the test programs of asan_programs below, which reach the project's own memory
# handling; "all": the whole suite), BHYDRO_FUZZ_SECONDS (default 60), BHYDRO_JOBS (default nproc).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
stages="${BHYDRO_STAGES:-release}"
fuzz_seconds="${BHYDRO_FUZZ_SECONDS:-60}"
asan_tests="${BHYDRO_ASAN_TESTS:-reduced}"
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

# The reduced asan stage: the test programs that reach the project's own memory handling (mesh
# loading and checks, every database reader, the panel solver on small meshes with its
# single-precision LU, flooding, the wetted surface, hostile input, the fuzz findings), and the
# ctest names of their suites; plus PackageConsumer (the consumer built with the same flags).
asan_programs=(mesh_test hostile_input_test hostile_cli_test fuzz_regression_test isolated_read_test database_io_test
               database_import_test capytaine_import_test wamit_import_test bem_solver_test flooding_test
               wetted_surface_test hydrostatics_test)
asan_suites='^(MeshTest|HostileInputTest|HostileCliTest|FuzzRegressionTest|IsolatedReadTest|DatabaseBemio|DatabaseJson|NemohImport|WamitImport|CapytaineImport|bemSolver|FloodingTest|FloodingValidateTest|WettedSurfaceTest|HydrostaticsTest)\.|^PackageConsumer$'

asan_stage() {
  banner "asan: clang -O1 build with -fsanitize=address,undefined (+ fuzzer coverage) in build-asan/, then the ${asan_tests} test set under the sanitizers"
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
        -DCMAKE_CXX_COMPILER=clang++ -DBHYDRO_FUZZ=ON -DBHYDRO_BUILD_BENCH=OFF -DBHYDRO_BUILD_PYTHON=OFF \
        "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG" >/dev/null || return 1
  # Each test gets UBSAN_OPTIONS/ASAN_OPTIONS/LSAN_OPTIONS from tests/CMakeLists.txt.
  if [ "$asan_tests" = all ]; then
    cmake --build "$root/build-asan" -j"$jobs" || return 1
    ctest --test-dir "$root/build-asan" --output-on-failure -j"$jobs" --timeout 2400 || return 1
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
    # The HDF5 and netCDF readers run in a child process (isolated_read.cpp); when the child
    # crashes inside libhdf5, AddressSanitizer symbolises its report before the child ends,
    # which took more than 10 s on a loaded machine: their limit is 30 s.
    local timeout=10
    case "$name" in fuzz_database_bemio|fuzz_database_capytaine) timeout=30 ;; esac
    printf -- '-- %s: %s s\n' "$name" "$fuzz_seconds"
    # New inputs go to the work folder (the first one), never into the repository's corpus.
    if ! (cd "$findings" && LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" "$harness" -max_total_time="$fuzz_seconds" -timeout="$timeout" -rss_limit_mb=2048 \
            -print_final_stats=1 "${seeds[@]}" 2>"$findings/$name.log"); then
      ok=1
      tail -n 60 "$findings/$name.log"
    fi
    if [ -n "$(own_sanitizer_reports "$findings/$name.log")" ]; then
      ok=1
      echo "$name: a sanitizer report in bullet-hydro's code, in a child process:"
      own_sanitizer_reports "$findings/$name.log"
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
