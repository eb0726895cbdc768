# One folder per unit; each adds its GoogleTest executables with ocpgen_add_test.
ocpgen_find_gtest()
ocpgen_find_ipopt()  # tests/qp and tests/ipopt compare with Ipopt
# QPs of the aircraft problem, read by the QP tests and benchmarks (tests/qp/data/README.md).
set(OCPGEN_QP_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/qp/data)

function(ocpgen_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    OCPGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OCPGEN_QP_DATA_DIR="${OCPGEN_QP_DATA_DIR}"
    OCPGEN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  ocpgen_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# Counts global operator new calls, for the no-allocation tests (tests/support/allocation_counter.hpp).
add_library(ocpgen_allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(ocpgen_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
ocpgen_warnings(ocpgen_allocation_counter)

# The cart-pole of models/cartpole.ocp, generated at build time (again when the model changes)
# for the tests that solve it (tests/ipopt: the exact Hessian; tests/ipopt_aircraft: the SQP
# agreements; tests/generated: the C interface): they link ocpgen_test_cartpole
# (tests/support/cartpole_cases.hpp sets it up).
if(TARGET ocpgen)
  ocpgen_add_solver(ocpgen_test_cartpole MODEL ${PROJECT_SOURCE_DIR}/models/cartpole.ocp NAME cartpole
                    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/cartpole)
endif()

foreach(unit expr ad emit qp model cli integrators rti generated ipopt ipopt_aircraft sim firmware docs layout)
  add_subdirectory(${unit})
endforeach()

# The CMake package from outside (tests/package/package_test.cmake): installs this build into a
# fresh prefix and builds a consumer project against it.
if(TARGET ocpgen)
  add_test(NAME Package.OutsideProjectBuildsAgainstTheInstalledPrefix
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
  set_tests_properties(Package.OutsideProjectBuildsAgainstTheInstalledPrefix PROPERTIES TIMEOUT 900)
endif()
