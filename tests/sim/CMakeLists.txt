# The simulator's parts (sim/) and its program (apps/flight_sim); absent when the simulator is off.
if(TARGET sim_campaign)
  find_package(nlohmann_json 3 REQUIRED)  # the CLI tests read the reports back
  ocpgen_add_test(sim_tests
    SOURCES trim_test.cpp plant_test.cpp reference_test.cpp schedules_test.cpp
            scenario_file_test.cpp summary_test.cpp closed_loop_test.cpp obstacle_reach_test.cpp
    LIBS sim_report)
  ocpgen_add_test(campaign_draw_test SOURCES campaign_draw_test.cpp LIBS sim_campaign)
  ocpgen_add_test(best_escape_test SOURCES best_escape_test.cpp LIBS sim_escape)
  ocpgen_add_test(flight_sim_cli_test SOURCES flight_sim_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(flight_sim_cli_test flight_sim)  # the test runs the program
  ocpgen_add_test(flight_campaign_cli_test SOURCES flight_campaign_cli_test.cpp
                  LIBS nlohmann_json::nlohmann_json)
  add_dependencies(flight_campaign_cli_test flight_sim)
  # Small campaigns under wind, model error and noise (docs/campaigns.md), failing on a run that does
  # not complete its scenario's checks. The U-turn and the aileron failure complete (nearly) every
  # draw and run with the suite; the other scenarios do not yet (docs/campaigns.md, "Results"), so all five
  # run under the label `campaign`, outside the suite: `ctest --test-dir build -L campaign`.
  foreach(campaign IN ITEMS uturn aileron-failure all)
    add_test(NAME flight_campaign_smoke_${campaign}
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/campaign.sh --runs 8 --seed 1 --shards 2
                     --scenario ${campaign} --out ${PROJECT_BINARY_DIR}/campaign-smoke-${campaign}
                     --require-complete)
    set_tests_properties(flight_campaign_smoke_${campaign} PROPERTIES TIMEOUT 1200
                         ENVIRONMENT FLIGHT_SIM=$<TARGET_FILE:flight_sim>)
  endforeach()
  set_tests_properties(flight_campaign_smoke_all PROPERTIES LABELS campaign)
endif()
