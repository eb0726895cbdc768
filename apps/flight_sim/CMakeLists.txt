# flight_sim: the closed-loop scenarios (docs/scenarios.md) and the Monte Carlo campaigns
# (docs/campaigns.md).
if(TARGET sim_campaign)
  add_executable(flight_sim main.cpp)
  target_link_libraries(flight_sim PRIVATE sim_nmpc sim_campaign sim_command_line fmt::fmt)
  ocpgen_warnings(flight_sim)
endif()
