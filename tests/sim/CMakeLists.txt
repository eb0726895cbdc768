# The scenario simulator's library and program (examples/flight); absent when examples are off.
if(TARGET flight_sim_lib)
  find_package(nlohmann_json 3 REQUIRED)  # the CLI tests read the reports back
  ocpgen_add_test(sim_tests
    SOURCES trim_test.cpp plant_test.cpp reference_test.cpp schedules_test.cpp
            scenario_file_test.cpp summary_test.cpp closed_loop_test.cpp obstacle_reach_test.cpp
    LIBS flight_sim_lib)
  ocpgen_add_test(campaign_draw_test SOURCES campaign_draw_test.cpp LIBS flight_campaign)
  ocpgen_add_test(best_escape_test SOURCES best_escape_test.cpp LIBS flight_escape)
  ocpgen_add_test(flight_sim_cli_test SOURCES flight_sim_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(flight_sim_cli_test flight_sim)  # the test runs the program
  ocpgen_add_test(flight_campaign_cli_test SOURCES flight_campaign_cli_test.cpp
                  LIBS nlohmann_json::nlohmann_json)
  add_dependencies(flight_campaign_cli_test flight_sim)
  # The CI's small campaign: 8 runs of each scenario under wind, model error and noise; fails on a
  # run that does not complete its scenario's checks (docs/campaigns.md).
  add_test(NAME flight_campaign_smoke
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/campaign.sh --runs 8 --seed 1 --shards 2
                   --out ${PROJECT_BINARY_DIR}/campaign-smoke --require-complete)
  set_tests_properties(flight_campaign_smoke PROPERTIES TIMEOUT 1200
                       ENVIRONMENT FLIGHT_SIM=${PROJECT_BINARY_DIR}/examples/flight/flight_sim)
endif()
