# The committed generated solvers, each a static library over the runtime (the heavy files are
# compiled once, in the library), and each one's Ipopt reference program (host only) when the
# reference library is built. cmake/OcpgenSolver.cmake lists the files of each profile.
# OCPGEN_GENERATED_DIR may point at a fresh generation instead of this folder.
set(OCPGEN_GENERATED_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE PATH "Folder holding the generated solvers")
include(OcpgenSolver)
set(aircraft_dir ${OCPGEN_GENERATED_DIR}/aircraft)
if(EXISTS ${aircraft_dir}/aircraft_solver.hpp)
  # aircraft_solver: portable (the tests); aircraft_solver_native: with -march=native for the
  # flight controller and the benchmarks (every file of one program must agree on the instruction
  # set and Eigen's alignment, so the two are never linked together); aircraft_solver_firmware:
  # the firmware profile, without the host-only file.
  ocpgen_solver_library(aircraft_solver NAME aircraft DIR ${aircraft_dir} PROFILE host)
  ocpgen_warnings(aircraft_solver)
  if(OCPGEN_NATIVE_ARCH)
    ocpgen_solver_library(aircraft_solver_native NAME aircraft DIR ${aircraft_dir} PROFILE host)
    ocpgen_warnings(aircraft_solver_native)
    ocpgen_native_arch(aircraft_solver_native)
  else()
    add_library(aircraft_solver_native ALIAS aircraft_solver)
  endif()
  ocpgen_solver_library(aircraft_solver_firmware NAME aircraft DIR ${aircraft_dir} PROFILE firmware)
  ocpgen_warnings(aircraft_solver_firmware)
endif()
if(TARGET ocpgen_reference AND EXISTS ${aircraft_dir}/aircraft_reference.cpp)
  add_executable(aircraft_reference ${aircraft_dir}/aircraft_reference.cpp)
  target_link_libraries(aircraft_reference PRIVATE aircraft_solver ocpgen_reference)
  ocpgen_warnings(aircraft_reference)
endif()
