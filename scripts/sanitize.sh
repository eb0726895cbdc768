#!/usr/bin/env bash
# The parts of the test suite that matter under AddressSanitizer and UndefinedBehaviorSanitizer,
# in their own build folder (build-asan): the generator (expressions, AD, emitter, model files,
# CLI), the QP solver and its residual, the integrators with their second derivatives, the NLP
# layer with the RTI and SQP solvers and the generated aircraft solver with its fault matrix. Left
# out: the closed-loop flights and the Ipopt comparisons (minutes each uninstrumented; they
# exercise the same runtime code as the tests kept). Any sanitizer report
# aborts its test (-fno-sanitize-recover=all), so the run passes only clean.
#   usage: scripts/sanitize.sh [build folder, default build-asan]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}
jobs=$(nproc)

targets=(
  expr_graph_test ad_derivative_test emit_text_test emit_aircraft_model_api_test
  model_parser_test model_errors_test model_lowering_test model_aircraft_test model_cpp_names_test
  model_builtins_test cli_test
  qp_aircraft_test qp_failure_modes_test qp_aircraft_rti_test qp_no_allocation_test qp_infeasibility_test
  qp_residual_test qp_packed_symmetric_test
  integrator_sensitivity_test integrator_order_test integrator_stiffness_test integrator_history_test
  integrator_second_derivatives_test
  rti_lq_test rti_sqp_test rti_curvature_test rti_exact_hessian_test rti_failure_test
  rti_closed_loop_test rti_allocation_test rti_nlp_layer_test rti_advanced_step_test
  generated_in_sync_test generated_aircraft_solver_test generated_fault_matrix_test
)

# GCC 12 reports false warnings inside libstdc++ once the sanitizers' checks are inlined:
# -Wrestrict in std::string's copy (generator/model/parser.cpp) and -Wmaybe-uninitialized in
# std::regex's std::function (generator/model/cpp_names.cpp), each an error under the project's
# -Werror; the normal build keeps checking both.
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1"
flags+=" -Wno-restrict -Wno-maybe-uninitialized"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -O1, the level the sanitizers' documentation suggests (-O3 under ASan builds far slower).
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DOCPGEN_BUILD_BENCH=OFF > /dev/null
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

# detect_leaks: the generator's tests allocate freely but must free what they allocate.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Each test program runs whole, from its own folder as ctest would run it (ctest's list also holds the
# tests of the programs not built here), two at a time; any failure fails the script.
run_one() {
  local exe
  exe=$(find "$1" -type f -name "$2" -perm -u+x | head -n 1)
  [ -n "$exe" ] || { echo "sanitize: $2 was not built" >&2; return 1; }
  (cd "$(dirname "$exe")" && "./$2" --gtest_brief=1 > "$2.sanitize.log" 2>&1) ||
    { echo "sanitize: $2 FAILED"; tail -n 60 "$(dirname "$exe")/$2.sanitize.log"; return 1; }
  echo "sanitize: $2 clean"
}
export -f run_one
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$0" {}' "$build"
