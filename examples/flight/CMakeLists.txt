# The closed-loop scenario simulator: the plant, references, scenario files and reports live in
# the library (tested by tests/sim); flight_sim adds the command line.
add_library(flight_sim_lib STATIC
  aerodynamics.cpp
  aircraft_plant.cpp
  attitude_reference.cpp
  closed_loop.cpp
  envelope.cpp
  path.cpp
  runtime_data.cpp
  scenario_file.cpp
  schedules.cpp
  summary.cpp
  summary_report.cpp
  time_series_csv.cpp
  trim.cpp)
target_include_directories(flight_sim_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)  # Debian's nlohmann-json3-dev: the reports' JSON
target_link_libraries(flight_sim_lib PUBLIC ocpgen::runtime Eigen3::Eigen Boost::boost fmt::fmt
                                            nlohmann_json::nlohmann_json)
ocpgen_warnings(flight_sim_lib)

# The generated-solver controller is the build's one heavy unit (~1 min): compiled once, linked by
# flight_sim and examples/rti_vs_nmpc.
add_library(flight_nmpc_controller STATIC nmpc_controller.cpp)
target_link_libraries(flight_nmpc_controller PUBLIC flight_sim_lib aircraft_solver)
ocpgen_warnings(flight_nmpc_controller)

# The best escape from a ball: an Ipopt NLP on the plant's model (host only).
add_library(flight_escape STATIC best_escape.cpp escape_nlp.cpp escape_report.cpp)
target_link_libraries(flight_escape PUBLIC flight_sim_lib ocpgen_reference)
ocpgen_warnings(flight_escape)

# The Monte Carlo campaign's draws and noise (no solver inside: tested in tests/sim).
add_library(flight_campaign STATIC campaign_draw.cpp measurement_noise.cpp)
target_link_libraries(flight_campaign PUBLIC flight_sim_lib)
ocpgen_warnings(flight_campaign)

add_executable(flight_sim main.cpp campaign_run.cpp)
target_link_libraries(flight_sim PRIVATE flight_nmpc_controller flight_escape flight_campaign CLI11::CLI11)
ocpgen_warnings(flight_sim)
