# A scenario: its file, the reference path and attitude, and the schedules of its events.
add_library(sim_scenario STATIC attitude_reference.cpp path.cpp scenario_file.cpp schedules.cpp)
target_include_directories(sim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_scenario PUBLIC sim_plant)
ocpgen_warnings(sim_scenario)
