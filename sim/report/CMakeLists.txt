# A run's summary and checks, summary.md / summary.json, the time series and run.json.
ocpgen_find_fmt()
find_package(nlohmann_json 3 REQUIRED)  # Debian's nlohmann-json3-dev
add_library(sim_report STATIC summary.cpp summary_report.cpp time_series_csv.cpp)
target_include_directories(sim_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_report PUBLIC sim_run nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
ocpgen_warnings(sim_report)
