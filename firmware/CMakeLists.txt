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

# The generated solver's own sources, if it has any besides its headers; its Ipopt reference
# program is host code.
file(GLOB aircraft_sources ${OCPGEN_GENERATED_DIR}/aircraft/*.cpp)
list(FILTER aircraft_sources EXCLUDE REGEX "_reference\\.cpp$")

add_executable(aircraft_steps
  aircraft_steps_main.cpp semihosting.cpp startup_mps2_an500.c no_heap.c ${aircraft_sources})
set_target_properties(aircraft_steps PROPERTIES SUFFIX .elf)
target_include_directories(aircraft_steps PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR} ${OCPGEN_ROOT}/runtime/include ${OCPGEN_GENERATED_DIR}/aircraft)
target_include_directories(aircraft_steps SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
target_compile_options(aircraft_steps PRIVATE -Wall -Wextra -pedantic -Werror
  -fstack-usage -fcallgraph-info=su)
target_link_options(aircraft_steps PRIVATE
  -T ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld -Wl,-Map=$<TARGET_FILE_DIR:aircraft_steps>/aircraft_steps.map)
set_property(TARGET aircraft_steps APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
