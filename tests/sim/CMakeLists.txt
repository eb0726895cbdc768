# The scenario simulator's library (examples/flight); absent when examples are switched off.
if(TARGET flight_sim_lib)
  ocpgen_add_test(sim_tests
    SOURCES trim_test.cpp plant_test.cpp reference_test.cpp schedules_test.cpp
            scenario_file_test.cpp summary_test.cpp closed_loop_test.cpp
    LIBS flight_sim_lib)
endif()
