# The committed generated aircraft solver (generated/aircraft): kept in sync with its model, and
# built as firmware is (its firmware profile: no host-only file, no exceptions, no RTTI, warnings
# as errors): no allocation, status and safe control on bad input, straight-and-level flight in
# closed loop with the simulator's plant.
if(TARGET ocpgen)
  ocpgen_add_test(generated_in_sync_test SOURCES in_sync_test.cpp)
  target_compile_definitions(generated_in_sync_test PRIVATE OCPGEN_EXECUTABLE="$<TARGET_FILE:ocpgen>")
  add_dependencies(generated_in_sync_test ocpgen)
endif()

if(TARGET aircraft_solver_firmware AND TARGET sim_plant)
  ocpgen_add_test(generated_aircraft_solver_test SOURCES aircraft_solver_test.cpp
                  LIBS aircraft_solver_firmware sim_plant ocpgen_allocation_counter)
  target_compile_options(generated_aircraft_solver_test PRIVATE -fno-exceptions -fno-rtti)
endif()

# The closed-loop scenario results (host code: the simulator's parts throw on bad files).
if(TARGET aircraft_solver AND TARGET sim_escape)
  ocpgen_add_test(generated_aircraft_scenarios_test SOURCES aircraft_scenarios_test.cpp
                  LIBS aircraft_solver sim_escape)
endif()

# The README's solver loop (examples/quickstart/firmware_loop.cpp), compiled and flown as printed.
if(TARGET aircraft_solver AND TARGET sim_plant)
  ocpgen_add_test(generated_quickstart_test
                  SOURCES quickstart_test.cpp ${PROJECT_SOURCE_DIR}/examples/quickstart/firmware_loop.cpp
                  LIBS aircraft_solver sim_plant)
  target_include_directories(generated_quickstart_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/quickstart)
endif()

# A model without parameters, constraints or comments, generated at build time and built with the
# firmware profile.
if(TARGET ocpgen)
  ocpgen_add_solver(no_parameters_solver MODEL models/no_parameters.ocp PROFILE firmware)
  ocpgen_warnings(no_parameters_solver)
  ocpgen_add_test(generated_no_parameters_test SOURCES no_parameters_test.cpp LIBS no_parameters_solver)
  target_compile_options(generated_no_parameters_test PRIVATE -fno-exceptions -fno-rtti)
endif()

# The C interface from a C11 program: the aircraft (firmware profile) and the cart-pole in one
# binary, straight-and-level flight through aircraft_c_api.h.
if(TARGET aircraft_solver_firmware AND TARGET ocpgen_test_cartpole)
  add_executable(generated_c_api_test c_api_test.c)
  set_target_properties(generated_c_api_test PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                         LINKER_LANGUAGE CXX)
  target_compile_options(generated_c_api_test PRIVATE -Wall -Wextra -pedantic -Werror)
  target_include_directories(generated_c_api_test PRIVATE ${PROJECT_SOURCE_DIR}/firmware)  # aircraft_trim.h
  target_link_libraries(generated_c_api_test PRIVATE aircraft_solver_firmware ocpgen_test_cartpole m)
  add_test(NAME GeneratedCApi.TwoSolversFlyFromC COMMAND generated_c_api_test)
endif()

# The run-time fault matrix: every fault's status, an applicable control and the recovery.
if(TARGET aircraft_solver AND TARGET sim_plant)
  ocpgen_add_test(generated_fault_matrix_test SOURCES fault_matrix_test.cpp fault_cases.cpp
                  LIBS aircraft_solver sim_plant)
endif()

# The aircraft in float (PRECISION float), generated at build time: the generated code and the
# runtime it instantiates compiled warning-clean with -Wdouble-promotion (no silent double
# arithmetic), flown through the U-turn beside the double build (docs/precision.md).
if(TARGET ocpgen AND TARGET aircraft_solver AND TARGET sim_escape)
  ocpgen_add_solver(aircraft_float_solver MODEL ${PROJECT_SOURCE_DIR}/models/aircraft.ocp NAME aircraft_f
                    PRECISION float PROFILE firmware)
  ocpgen_warnings(aircraft_float_solver)
  target_compile_options(aircraft_float_solver PRIVATE -Wdouble-promotion)
  ocpgen_add_test(generated_float_uturn_test SOURCES float_uturn_test.cpp
                  LIBS aircraft_solver aircraft_float_solver sim_escape)
endif()
