# The closed loop: controller and plant, one sampling period at a time, and what a run records.
add_library(sim_run STATIC closed_loop.cpp)
target_include_directories(sim_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_run PUBLIC sim_control)
ocpgen_warnings(sim_run)
