# The CMake package from outside: install this build into a fresh prefix, build the consumer
# project against it (find_package(ocpgen), ocpgen_add_solver) and run it; change a file the
# model includes and check that the build generates again; check that PRECISION float is refused
# with a clear message; configure a parent project that takes the runtime by add_subdirectory.
# Run as: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P package_test.cmake
function(run)
  cmake_parse_arguments(ARG "EXPECT_FAILURE" "OUTPUT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${ARG_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(ARG_EXPECT_FAILURE AND rc EQUAL 0)
    message(FATAL_ERROR "expected a failure: ${ARG_COMMAND}\n${out}${err}")
  elseif(NOT ARG_EXPECT_FAILURE AND NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARG_COMMAND}\n${out}${err}")
  endif()
  if(ARG_OUTPUT)
    set(${ARG_OUTPUT} "${out}${err}" PARENT_SCOPE)
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed bin/ocpgen include/ocpgen/rti.hpp include/ocpgen/qp/riccati_ipm.hpp
                  share/ocpgen/templates/solver.hpp.mustache lib/cmake/ocpgen/ocpgenConfig.cmake
                  lib/cmake/ocpgen/OcpgenSolver.cmake)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()

file(COPY ${SOURCE_DIR}/tests/package/consumer/ DESTINATION ${consumer})
run(COMMAND ${CMAKE_COMMAND} -S ${consumer} -B ${consumer}/build -DCMAKE_PREFIX_PATH=${prefix}
            -DCMAKE_BUILD_TYPE=Release)
run(COMMAND ${CMAKE_COMMAND} --build ${consumer}/build)
run(COMMAND ${consumer}/build/consumer OUTPUT first)
message(STATUS "consumer: ${first}")

# The included file changes: the next build generates and compiles again, with the new constant.
file(READ ${consumer}/model/oscillator_constants.ocp constants)
string(REPLACE "const f_max = 5" "const f_max = 0.5" constants "${constants}")
file(WRITE ${consumer}/model/oscillator_constants.ocp "${constants}")
run(COMMAND ${CMAKE_COMMAND} --build ${consumer}/build OUTPUT rebuild)
if(NOT rebuild MATCHES "ocpgen: generating the solver oscillator")
  message(FATAL_ERROR "changing an included file did not generate again:\n${rebuild}")
endif()
run(COMMAND ${consumer}/build/consumer OUTPUT second)
if(NOT second MATCHES "u0 = -0\\.500000")
  message(FATAL_ERROR "the regenerated solver does not have the new bound f_max = 0.5: ${second}")
endif()
run(COMMAND ${CMAKE_COMMAND} --build ${consumer}/build OUTPUT unchanged)
if(unchanged MATCHES "ocpgen: generating")
  message(FATAL_ERROR "nothing changed, yet the build generated again:\n${unchanged}")
endif()

run(COMMAND ${CMAKE_COMMAND} -S ${consumer} -B ${WORK_DIR}/float -DCMAKE_PREFIX_PATH=${prefix}
            -DCONSUMER_PRECISION=half EXPECT_FAILURE OUTPUT refused)
# CMake wraps the message's lines: match across the break.
if(NOT refused MATCHES "PRECISION must be double or float,[ \n]+not 'half'")
  message(FATAL_ERROR "PRECISION half was not refused clearly:\n${refused}")
endif()

run(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/parent -B ${WORK_DIR}/parent
            -DOCPGEN_SOURCE_DIR=${SOURCE_DIR})
message(STATUS "package test passed")
