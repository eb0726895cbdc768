# One folder per unit; each adds its GoogleTest executables with ocpgen_add_test.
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

# The cart-pole of models/cartpole.ocp, generated once at build time for the tests that solve it
# (tests/ipopt: the exact Hessian; tests/ipopt_aircraft: the SQP agreements): they link
# ocpgen_test_cartpole for its folder (tests/support/cartpole_cases.hpp sets it up).
if(TARGET ocpgen)
  set(cartpole_dir ${CMAKE_CURRENT_BINARY_DIR}/cartpole)
  set(cartpole_files ${cartpole_dir}/cartpole_model.hpp ${cartpole_dir}/cartpole_solver.hpp
                     ${cartpole_dir}/cartpole_reference.cpp)
  add_custom_command(
    OUTPUT ${cartpole_files}
    # The folder is the build's own: cleared first, so one written before ocpgen kept a manifest
    # (which generate needs to replace a folder) does not stop the build.
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${cartpole_dir}
    COMMAND ocpgen generate ${PROJECT_SOURCE_DIR}/models/cartpole.ocp -o ${cartpole_dir}
    DEPENDS ocpgen ${PROJECT_SOURCE_DIR}/models/cartpole.ocp
    COMMENT "Generating the cart-pole solver for the tests")
  add_custom_target(ocpgen_cartpole_generated DEPENDS ${cartpole_files})
  add_library(ocpgen_test_cartpole INTERFACE)
  target_include_directories(ocpgen_test_cartpole INTERFACE ${cartpole_dir})
  add_dependencies(ocpgen_test_cartpole ocpgen_cartpole_generated)
endif()

foreach(unit expr ad emit qp model cli integrators rti generated ipopt ipopt_aircraft sim firmware docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${unit}/CMakeLists.txt)
    add_subdirectory(${unit})
  endif()
endforeach()
