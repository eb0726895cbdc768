add_executable(bench_rti rti_bench.cpp)
target_link_libraries(bench_rti PRIVATE ocpgen::runtime benchmark::benchmark)
target_include_directories(bench_rti PRIVATE ${PROJECT_SOURCE_DIR}/tests/integrators/models
                                             ${PROJECT_SOURCE_DIR}/tests/support)
ocpgen_warnings(bench_rti)
# The generated aircraft (generated/aircraft), when it is in the tree.
if(TARGET aircraft_solver)
  add_executable(bench_rti_aircraft rti_aircraft_bench.cpp)
  target_link_libraries(bench_rti_aircraft PRIVATE aircraft_solver benchmark::benchmark)
  ocpgen_warnings(bench_rti_aircraft)
endif()
