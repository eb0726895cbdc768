#!/usr/bin/env bash
# Fuzzes the model front end (generator/model/fuzz_parser.cpp: any bytes as a model file must give
# a problem or diagnostics) with libFuzzer under AddressSanitizer and UndefinedBehaviorSanitizer,
# for a bounded time. Fails on a crash, a leak, a timeout, running out of memory or any sanitizer
# report; prints the executions and the coverage (libFuzzer's cov and ft) of the run.
#
#   scripts/fuzz.sh [SECONDS]     (default 60)
#
# Builds only the fuzz target and the libraries it needs, with clang, in build-fuzz/ (override
# with OCPGEN_FUZZ_BUILD). Seeds: models/, tests/model/bad/ and tests/fuzz/corpus/; inputs that
# find new coverage go to build-fuzz/fuzz_corpus/, a failing input to build-fuzz/fuzz_artifacts/.
set -euo pipefail

seconds=${1:-60}
if ! [[ $seconds =~ ^[0-9]+$ ]] || (( seconds < 1 )); then
  echo "usage: scripts/fuzz.sh [SECONDS]" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${OCPGEN_FUZZ_BUILD:-$root/build-fuzz}
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

# Every library compiled here is instrumented (fuzzer-no-link), so coverage guides the search
# through the expression graph too and the sanitizers see all of the front end.
mkdir -p "$build"
sanitizers="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      "${launcher[@]}" -DCMAKE_CXX_FLAGS="$sanitizers" -DOCPGEN_FUZZ=ON \
      -DOCPGEN_BUILD_TESTS=OFF -DOCPGEN_BUILD_BENCH=OFF -DOCPGEN_BUILD_EXAMPLES=OFF > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j2 --target ocpgen_fuzz_parser > "$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log" >&2; exit 1; }

corpus=$build/fuzz_corpus
artifacts=$build/fuzz_artifacts
rm -rf "$artifacts"
mkdir -p "$corpus" "$artifacts"
log=$build/fuzz.log
fuzzer=$build/generator/model/ocpgen_fuzz_parser
[[ -x $fuzzer ]] || { echo "fuzz: $fuzzer was not built" >&2; exit 1; }
seeds=("$root/models" "$root/tests/model/bad")
if [[ -d $root/tests/fuzz/corpus ]]; then seeds+=("$root/tests/fuzz/corpus"); fi

# -max_len: above the largest model (aircraft.ocp, 7.5 kB); -rss_limit_mb and -timeout turn
# runaway memory or time for one input into a failure; -error_exitcode makes any report fail.
set +e
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
  "$fuzzer" -max_total_time="$seconds" -max_len=16384 -rss_limit_mb=2048 -timeout=10 \
  -error_exitcode=77 -timeout_exitcode=78 -print_final_stats=1 -artifact_prefix="$artifacts/" \
  "$corpus" "${seeds[@]}" > "$log" 2>&1
status=$?
set -e

# Each figure is optional here (a run that failed early prints none), hence the `|| true`s under
# pipefail: the verdict below must still be reached and printed.
executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
final=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
cov=$(grep -o 'cov: [0-9]*' <<< "$final" | grep -o '[0-9]*' || true)
ft=$(grep -o 'ft: [0-9]*' <<< "$final" | grep -o '[0-9]*' || true)
inputs=$(find "$corpus" -type f | wc -l)
if (( status != 0 )) || grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|SUMMARY: ' "$log"; then
  { grep -E -A30 'ERROR: |runtime error:|==[0-9]+==' "$log" || tail -n 20 "$log"; } | head -80 >&2
  echo "fuzz: FAILED after ${executions:-?} executions (exit $status); the input is in $artifacts/, the log in $log" >&2
  exit 1
fi
echo "fuzz: ${executions:-?} executions in ${seconds} s, cov ${cov:-?}, ft ${ft:-?}, corpus ${inputs} new inputs; no crash, leak, timeout or sanitizer report"
