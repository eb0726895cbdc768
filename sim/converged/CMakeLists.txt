# Ipopt solving the aircraft OCP to convergence at every step, as a Controller: the yardstick of
# apps/rti_vs_nmpc (host only).
if(TARGET ocpgen_reference)
  add_library(sim_converged STATIC ipopt_nmpc_controller.cpp)
  target_include_directories(sim_converged PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sim_converged PUBLIC sim_control aircraft_solver ocpgen_reference)
  ocpgen_warnings(sim_converged)
endif()
