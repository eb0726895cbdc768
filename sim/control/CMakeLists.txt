# What the closed loop drives: the Controller interface and the runtime data it is given; the
# adapter onto any generated RTI solver (header only: the user instantiates it with the solver
# build it links) and the aircraft's policy for it.
add_library(sim_control STATIC runtime_data.cpp)
target_include_directories(sim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_control PUBLIC sim_scenario)
ocpgen_warnings(sim_control)
