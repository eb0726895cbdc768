# The integrator study on the aircraft (docs/integrators.md): accuracy against an adaptive
# reference, linear stability and time per interval of every integrator option, on the Model
# emitted from tests/emit/aircraft_ode.
set(emit_tests ${PROJECT_SOURCE_DIR}/tests/emit)
add_executable(bench_integrators_generate ${emit_tests}/generate_test_sources.cpp ${emit_tests}/aircraft_ode.cpp
                                          ${emit_tests}/test_functions.cpp)
target_link_libraries(bench_integrators_generate PRIVATE ocpgen_emit)
target_include_directories(bench_integrators_generate PRIVATE ${emit_tests})
ocpgen_warnings(bench_integrators_generate)
set(bench_integrators_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${bench_integrators_dir})
set(bench_model_sources ${bench_integrators_dir}/aircraft_test_model.cpp
                        ${bench_integrators_dir}/aircraft_test_model_host.cpp)
add_custom_command(
  OUTPUT ${bench_integrators_dir}/aircraft_test_model.hpp ${bench_integrators_dir}/emitted_test_functions.hpp
         ${bench_model_sources}
  COMMAND bench_integrators_generate ${bench_integrators_dir}
  DEPENDS bench_integrators_generate
  COMMENT "Emitting the aircraft model for bench_integrators")
add_custom_target(bench_integrators_generated DEPENDS ${bench_integrators_dir}/aircraft_test_model.hpp)

add_executable(bench_integrators main.cpp flight_envelope.cpp reference_flow.cpp stability.cpp
                                 options_rk4.cpp options_radau2.cpp options_radau3.cpp options_gauss2.cpp
                                 ${bench_model_sources})
target_include_directories(bench_integrators PRIVATE ${bench_integrators_dir})
target_link_libraries(bench_integrators PRIVATE ocpgen::runtime Boost::boost fmt::fmt benchmark::benchmark)
add_dependencies(bench_integrators bench_integrators_generated)
ocpgen_warnings(bench_integrators)
