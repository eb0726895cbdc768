# The RTI phases on the hand-written pendulum, per integrator family (the aircraft's are
# ocpgen_bench's, bench/ocpgen_bench).
add_executable(bench_rti rti_bench.cpp)
target_link_libraries(bench_rti PRIVATE ocpgen::runtime benchmark::benchmark)
target_include_directories(bench_rti PRIVATE ${PROJECT_SOURCE_DIR}/tests/integrators/models
                                             ${PROJECT_SOURCE_DIR}/tests/support)
ocpgen_warnings(bench_rti)
