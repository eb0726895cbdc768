# The Monte Carlo campaigns (docs/campaigns.md): each run's draw from its seed, the measurement
# noise, and one shard of runs flown with whatever controller the caller makes.
if(TARGET sim_escape)
  ocpgen_find_fmt()
  add_library(sim_campaign STATIC campaign_draw.cpp campaign_run.cpp measurement_noise.cpp)
  target_include_directories(sim_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sim_campaign PUBLIC sim_escape PRIVATE fmt::fmt)
  ocpgen_warnings(sim_campaign)
endif()
