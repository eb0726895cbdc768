# The committed generated solvers, each a static library over the runtime (the heavy files are
# compiled once, in the library), and each one's Ipopt reference program (host only) when the
# reference library is built. cmake/OcpgenSolver.cmake lists the files of each profile.
# OCPGEN_GENERATED_DIR may point at a fresh generation instead of this folder.
set(OCPGEN_GENERATED_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE PATH "Folder holding the generated solvers")
include(OcpgenSolver)
set(aircraft_dir ${OCPGEN_GENERATED_DIR}/aircraft)
# aircraft_solver: the host profile (the tests, the simulator, the benchmarks), compiled for the
# build's one instruction set (OCPGEN_ISA); aircraft_solver_firmware: the firmware profile,
# without the host-only file.
ocpgen_solver_library(aircraft_solver NAME aircraft DIR ${aircraft_dir} PROFILE host)
ocpgen_warnings(aircraft_solver)
ocpgen_solver_library(aircraft_solver_firmware NAME aircraft DIR ${aircraft_dir} PROFILE firmware)
ocpgen_warnings(aircraft_solver_firmware)
if(TARGET ocpgen_reference)
  add_executable(aircraft_reference ${aircraft_dir}/aircraft_reference.cpp)
  target_link_libraries(aircraft_reference PRIVATE aircraft_solver ocpgen_reference)
  ocpgen_warnings(aircraft_reference)
endif()
