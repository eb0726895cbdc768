# The committed generated aircraft solver (generated/aircraft): kept in sync with its model, and
# built as firmware is (no exceptions, no RTTI, warnings as errors): no allocation, status and safe
# control on bad input, straight-and-level flight in closed loop with the simulator's plant.
if(TARGET ocpgen)
  ocpgen_add_test(generated_in_sync_test SOURCES in_sync_test.cpp)
  target_compile_definitions(generated_in_sync_test PRIVATE OCPGEN_EXECUTABLE="$<TARGET_FILE:ocpgen>")
  add_dependencies(generated_in_sync_test ocpgen)
endif()

if(TARGET aircraft_solver AND TARGET flight_sim_lib)
  ocpgen_add_test(generated_aircraft_solver_test SOURCES aircraft_solver_test.cpp
                  LIBS aircraft_solver flight_sim_lib ocpgen_allocation_counter)
  target_compile_options(generated_aircraft_solver_test PRIVATE -fno-exceptions -fno-rtti)
endif()

# Issue 7's closed-loop scenario results (host code: the simulator library throws on bad files).
if(TARGET aircraft_solver AND TARGET flight_sim_lib)
  ocpgen_add_test(generated_aircraft_scenarios_test SOURCES aircraft_scenarios_test.cpp
                  LIBS aircraft_solver flight_sim_lib flight_escape)
endif()

# The run-time fault matrix: every fault's status, an applicable control and the recovery.
if(TARGET aircraft_solver AND TARGET flight_sim_lib)
  ocpgen_add_test(generated_fault_matrix_test SOURCES fault_matrix_test.cpp fault_cases.cpp
                  LIBS aircraft_solver flight_sim_lib)
endif()
