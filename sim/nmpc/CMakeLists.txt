# The generated aircraft solver as a Controller: the simulator's one heavy unit (~1 min), compiled
# once and linked by both programs of apps/.
add_library(sim_nmpc STATIC nmpc_controller.cpp)
target_include_directories(sim_nmpc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_nmpc PUBLIC sim_control aircraft_solver)
ocpgen_warnings(sim_nmpc)
