# Generator speed (build the aircraft ODE, differentiate, emit) and the speed of the emitted code
# (f, its sparse Jacobian, the variational product), with operation counts as counters.
set(emit_tests ${PROJECT_SOURCE_DIR}/tests/emit)
add_library(bench_symbolic_support STATIC ${emit_tests}/aircraft_ode.cpp ${emit_tests}/test_functions.cpp)
target_link_libraries(bench_symbolic_support PUBLIC ocpgen_emit)
target_include_directories(bench_symbolic_support PUBLIC ${emit_tests})
ocpgen_warnings(bench_symbolic_support)

add_executable(bench_symbolic_generate ${emit_tests}/generate_test_sources.cpp)
target_link_libraries(bench_symbolic_generate PRIVATE bench_symbolic_support)
ocpgen_warnings(bench_symbolic_generate)
set(bench_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${bench_generated})
add_custom_command(
  OUTPUT ${bench_generated}/emitted_test_functions.hpp ${bench_generated}/aircraft_test_model.hpp
  COMMAND bench_symbolic_generate ${bench_generated}
  DEPENDS bench_symbolic_generate
  COMMENT "Emitting the aircraft functions for bench_symbolic")
add_custom_target(bench_symbolic_generated DEPENDS ${bench_generated}/emitted_test_functions.hpp)

add_executable(bench_symbolic generator_bench.cpp emitted_bench.cpp)
target_link_libraries(bench_symbolic PRIVATE bench_symbolic_support benchmark::benchmark benchmark::benchmark_main)
target_include_directories(bench_symbolic PRIVATE ${bench_generated})
add_dependencies(bench_symbolic bench_symbolic_generated)
ocpgen_warnings(bench_symbolic)
