# A project outside ocpgen that uses its installed package: find_package(ocpgen) and
# ocpgen_add_solver, which generates the solver of model/oscillator.ocp at build time.
cmake_minimum_required(VERSION 3.25)
project(ocpgen_consumer LANGUAGES CXX)

find_package(ocpgen 0.1 REQUIRED)
if(NOT EXISTS ${OCPGEN_TEMPLATE_DIR}/solver.hpp.mustache)
  message(FATAL_ERROR "the package's templates are missing from ${OCPGEN_TEMPLATE_DIR}")
endif()

set(CONSUMER_PRECISION double CACHE STRING "PRECISION given to ocpgen_add_solver")
ocpgen_add_solver(oscillator_solver MODEL model/oscillator.ocp NAME oscillator PRECISION ${CONSUMER_PRECISION}
                  PROFILE firmware)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE oscillator_solver)
