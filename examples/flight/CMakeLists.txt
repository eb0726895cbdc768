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
target_link_libraries(flight_sim_lib PUBLIC ocpgen::runtime Eigen3::Eigen Boost::boost fmt::fmt)
ocpgen_warnings(flight_sim_lib)

# The generated-solver controller is the build's one heavy unit (~1 min): compiled once, linked by
# flight_sim and examples/rti_vs_nmpc.
add_library(flight_nmpc_controller STATIC nmpc_controller.cpp)
target_link_libraries(flight_nmpc_controller PUBLIC flight_sim_lib aircraft_solver_native)
ocpgen_warnings(flight_nmpc_controller)
ocpgen_native_arch(flight_nmpc_controller)

add_executable(flight_sim main.cpp)
target_link_libraries(flight_sim PRIVATE flight_nmpc_controller CLI11::CLI11)
ocpgen_warnings(flight_sim)
