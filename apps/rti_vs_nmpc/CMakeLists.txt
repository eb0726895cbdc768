# rti_vs_nmpc: the RTI controller against Ipopt solved to convergence at every step, in closed
# loop on a scenario (docs/reference.md). Offline (minutes), not a test.
if(TARGET sim_converged)
  add_executable(rti_vs_nmpc main.cpp comparison.cpp stage_cost.cpp)
  target_link_libraries(rti_vs_nmpc PRIVATE sim_nmpc sim_converged sim_report sim_command_line fmt::fmt)
  ocpgen_warnings(rti_vs_nmpc)
endif()
