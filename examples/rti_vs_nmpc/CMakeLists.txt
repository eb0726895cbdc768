# rti_vs_nmpc: the RTI controller against Ipopt solved to convergence at every step, in closed
# loop on a scenario (issue 6). Offline (minutes), not a test. Needs the reference library.
if(TARGET ocpgen_reference AND TARGET flight_nmpc_controller)
  set(flight_dir ${PROJECT_SOURCE_DIR}/examples/flight)
  add_executable(rti_vs_nmpc
    main.cpp
    comparison.cpp
    stage_cost.cpp
    ${flight_dir}/ipopt_nmpc_controller.cpp)
  target_link_libraries(rti_vs_nmpc PRIVATE flight_nmpc_controller ocpgen_reference CLI11::CLI11)
  ocpgen_warnings(rti_vs_nmpc)
endif()
