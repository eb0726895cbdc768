# Generator speed (build the aircraft ODE, differentiate, emit) and the speed of the emitted code
# (f, its sparse Jacobian, the variational product), with operation counts as counters.
# The aircraft functions and their emission come from tests/emit (emit_test_support and its
# generate_test_sources), so this needs the tests.
if(NOT TARGET emit_test_support)
  return()
endif()
set(bench_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${bench_generated})
add_custom_command(
  OUTPUT ${bench_generated}/emitted_test_functions.hpp ${bench_generated}/aircraft_test_model.hpp
  COMMAND generate_test_sources ${bench_generated}
  DEPENDS generate_test_sources
  COMMENT "Emitting the aircraft functions for bench_symbolic")
add_custom_target(bench_symbolic_generated DEPENDS ${bench_generated}/emitted_test_functions.hpp)

add_executable(bench_symbolic generator_bench.cpp emitted_bench.cpp)
target_link_libraries(bench_symbolic PRIVATE emit_test_support benchmark::benchmark benchmark::benchmark_main)
target_include_directories(bench_symbolic PRIVATE ${bench_generated})
add_dependencies(bench_symbolic bench_symbolic_generated)
ocpgen_warnings(bench_symbolic)
