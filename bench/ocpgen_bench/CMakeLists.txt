# ocpgen_bench: one Google Benchmark program with the names docs/performance.md lists. It needs the
# committed aircraft solver, the simulator (the U-turn gives the representative points), the
# generator (the N = 50 and 100 solvers are generated at build time) and the Ipopt reference.
if(NOT TARGET aircraft_solver OR NOT TARGET sim_run OR NOT TARGET ocpgen_reference OR NOT TARGET ocpgen)
  message(STATUS "ocpgen_bench: skipped (needs the generated solvers, the simulator, Ipopt and the generator)")
  return()
endif()

# models/aircraft.ocp with `intervals` shooting intervals of the same 0.5 s (the horizon grows
# to intervals / 2 s): the cost per interval and the sampling period stay as they are, so the
# step's growth in N is the solver's, and the U-turn's measured states replay at every N.
# Written at configure time (again when the model changes), then generated at build time.
function(ocpgen_bench_aircraft_solver intervals)
  set(model_dir ${PROJECT_SOURCE_DIR}/models)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/models)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${model_dir}/aircraft.ocp ${model_dir}/aircraft_constants.ocp)
  file(READ ${model_dir}/aircraft.ocp text)
  math(EXPR horizon "${intervals} / 2")
  foreach(key_value "horizon = 10 ;horizon = ${horizon} " "intervals = 20 ;intervals = ${intervals} ")
    list(GET key_value 0 from)
    list(GET key_value 1 to)
    string(FIND "${text}" "${from}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "ocpgen_bench: models/aircraft.ocp has no '${from}' to change")
    endif()
    string(REPLACE "${from}" "${to}" text "${text}")
  endforeach()
  file(WRITE ${out_dir}/aircraft_n${intervals}.ocp.new "${text}")
  configure_file(${out_dir}/aircraft_n${intervals}.ocp.new ${out_dir}/aircraft_n${intervals}.ocp COPYONLY)
  configure_file(${model_dir}/aircraft_constants.ocp ${out_dir}/aircraft_constants.ocp COPYONLY)
  ocpgen_add_solver(bench_aircraft_n${intervals}_solver MODEL ${out_dir}/aircraft_n${intervals}.ocp NAME aircraft_n${intervals})
  ocpgen_warnings(bench_aircraft_n${intervals}_solver)
endfunction()
ocpgen_bench_aircraft_solver(50)
ocpgen_bench_aircraft_solver(100)

add_executable(ocpgen_bench main.cpp uturn_flight.cpp rti_aircraft.cpp rti_aircraft_n50.cpp rti_aircraft_n100.cpp
                            qp.cpp ipopt_solve.cpp callgrind_phases.cpp
                            qp_condensed.cpp)
target_include_directories(ocpgen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/qp ${PROJECT_SOURCE_DIR}/bench/qp)
target_link_libraries(ocpgen_bench PRIVATE aircraft_solver bench_aircraft_n50_solver bench_aircraft_n100_solver
                                           sim_run ocpgen_reference benchmark::benchmark)
target_compile_definitions(ocpgen_bench PRIVATE OCPGEN_QP_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/qp/data"
                                                OCPGEN_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios")
ocpgen_warnings(ocpgen_bench)
# The float QP and, with the float aircraft of tests/generated, the float RTI phases (each file
# registers its benchmarks itself).
target_sources(ocpgen_bench PRIVATE qp_float.cpp)
if(TARGET aircraft_float_solver)
  target_sources(ocpgen_bench PRIVATE rti_aircraft_float.cpp)
  target_link_libraries(ocpgen_bench PRIVATE aircraft_float_solver)
endif()

# Its tests (tests/bench): every required name is listed, and the representative points are the
# closed loop's, with envelope rows active, and copies of them are independent solvers.
if(OCPGEN_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME OcpgenBench.ListsEveryRequiredName
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/bench/check_bench_names.py $<TARGET_FILE:ocpgen_bench>)
  add_test(NAME OcpgenBench.RepresentativePointsAreTheClosedLoops COMMAND ocpgen_bench --check)
endif()
