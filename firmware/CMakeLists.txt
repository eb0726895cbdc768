# Cross build of the committed aircraft solver for a Cortex-M7 (QEMU mps2-an500): the image that
# tests/firmware runs under QEMU, with the per-function stack usage and call graph
# (-fstack-usage, -fcallgraph-info=su) beside its objects and a linker map.
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=firmware/arm-none-eabi.cmake \
#         -DEIGEN3_INCLUDE_DIR=/usr/include/eigen3
#   cmake --build build-fw        # build-fw/aircraft_steps.elf
cmake_minimum_required(VERSION 3.25)
project(ocpgen_firmware LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)

get_filename_component(OCPGEN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(OCPGEN_GENERATED_DIR ${OCPGEN_ROOT}/generated CACHE PATH "Folder holding the generated solvers")
# Eigen is header-only: only its headers are needed, not a package for the target.
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATH_SUFFIXES eigen3 PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)

# The generated solver's files of the firmware profile (cmake/OcpgenSolver.cmake: everything but
# the host-only model functions and the Ipopt reference), with OCPGEN_AIRCRAFT_FIRMWARE defined.
include(${OCPGEN_ROOT}/cmake/OcpgenSolver.cmake)
ocpgen_solver_sources(aircraft ${OCPGEN_GENERATED_DIR}/aircraft firmware aircraft_sources)

# The aircraft solver once, for both images; its objects' stack usage and call graph are read
# with each image's own (tests/firmware).
add_library(aircraft_firmware STATIC ${aircraft_sources})
target_include_directories(aircraft_firmware PUBLIC ${OCPGEN_ROOT}/runtime/include ${OCPGEN_GENERATED_DIR}/aircraft)
target_include_directories(aircraft_firmware SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
target_compile_definitions(aircraft_firmware PUBLIC OCPGEN_AIRCRAFT_FIRMWARE)

set(warnings_and_stack -Wall -Wextra -pedantic -Werror -fstack-usage -fcallgraph-info=su)
target_compile_options(aircraft_firmware PRIVATE ${warnings_and_stack})

# mps2_an500_image(<target> <sources>...): an image of the board, its linker map beside it.
function(mps2_an500_image target)
  add_executable(${target} ${ARGN} semihosting.cpp startup_mps2_an500.c no_heap.c)
  set_target_properties(${target} PROPERTIES SUFFIX .elf)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${warnings_and_stack})
  target_link_options(${target} PRIVATE
    -T ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
endfunction()

mps2_an500_image(aircraft_steps aircraft_steps_main.cpp)
target_link_libraries(aircraft_steps PRIVATE aircraft_firmware)

# The aircraft in float (PRECISION float) for the single-precision FPU (fpv5-sp-d16), when the host
# build hands over the folder it generated it into (tests/firmware passes aircraft_f): the same
# steps as aircraft_steps, every object of the image built with the single-precision FPU.
set(OCPGEN_AIRCRAFT_FLOAT_DIR "" CACHE PATH "Folder of the generated float aircraft solver aircraft_f (optional)")
if(OCPGEN_AIRCRAFT_FLOAT_DIR)
  set(single_precision_fpu -mfpu=fpv5-sp-d16)
  ocpgen_solver_sources(aircraft_f ${OCPGEN_AIRCRAFT_FLOAT_DIR} firmware aircraft_f_sources)
  add_library(aircraft_f_firmware STATIC ${aircraft_f_sources})
  target_include_directories(aircraft_f_firmware PUBLIC ${OCPGEN_ROOT}/runtime/include ${OCPGEN_AIRCRAFT_FLOAT_DIR})
  target_include_directories(aircraft_f_firmware SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
  target_compile_definitions(aircraft_f_firmware PUBLIC OCPGEN_AIRCRAFT_F_FIRMWARE)
  target_compile_options(aircraft_f_firmware PRIVATE ${warnings_and_stack} -Wdouble-promotion ${single_precision_fpu})
  mps2_an500_image(aircraft_float_steps aircraft_steps_main.cpp)
  target_compile_definitions(aircraft_float_steps PRIVATE OCPGEN_STEPS_SOLVER=aircraft_f
                                                          [[OCPGEN_STEPS_HEADER="aircraft_f_solver.hpp"]])
  target_compile_options(aircraft_float_steps PRIVATE ${single_precision_fpu})
  target_link_options(aircraft_float_steps PRIVATE ${single_precision_fpu})
  target_link_libraries(aircraft_float_steps PRIVATE aircraft_f_firmware)
endif()

# Two solvers in one image through their C interfaces, when the host build hands over a second
# generated solver (tests/firmware passes the cart-pole it generates at build time).
set(OCPGEN_CARTPOLE_DIR "" CACHE PATH "Folder of the generated cart-pole solver (optional)")
if(OCPGEN_CARTPOLE_DIR)
  ocpgen_solver_sources(cartpole ${OCPGEN_CARTPOLE_DIR} firmware cartpole_sources)
  add_library(cartpole_firmware STATIC ${cartpole_sources})
  target_include_directories(cartpole_firmware PUBLIC ${OCPGEN_ROOT}/runtime/include ${OCPGEN_CARTPOLE_DIR})
  target_include_directories(cartpole_firmware SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
  target_compile_definitions(cartpole_firmware PUBLIC OCPGEN_CARTPOLE_FIRMWARE)
  target_compile_options(cartpole_firmware PRIVATE ${warnings_and_stack})
  mps2_an500_image(two_solvers two_solvers_main.c)
  target_link_libraries(two_solvers PRIVATE aircraft_firmware cartpole_firmware)
endif()
