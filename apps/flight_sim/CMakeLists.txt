# flight_sim: the closed-loop scenarios (docs/scenarios.md) and the Monte Carlo campaigns
# (docs/campaigns.md).
if(TARGET sim_campaign)
  # stage_cost.cpp: rti_vs_nmpc's closed-loop cost meter, for the cost each run prints
  add_executable(flight_sim main.cpp ${PROJECT_SOURCE_DIR}/apps/rti_vs_nmpc/stage_cost.cpp)
  target_include_directories(flight_sim PRIVATE ${PROJECT_SOURCE_DIR}/apps/rti_vs_nmpc)
  target_link_libraries(flight_sim PRIVATE sim_nmpc sim_campaign sim_command_line fmt::fmt)
  ocpgen_warnings(flight_sim)
endif()
