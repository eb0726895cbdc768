# The committed generated solvers, each an interface library over the runtime, and each one's
# Ipopt reference program (host only) when the reference library is built.
# OCPGEN_GENERATED_DIR may point at a fresh generation instead of this folder.
set(OCPGEN_GENERATED_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE PATH "Folder holding the generated solvers")
if(EXISTS ${OCPGEN_GENERATED_DIR}/aircraft/aircraft_solver.hpp)
  add_library(aircraft_solver INTERFACE)
  target_include_directories(aircraft_solver INTERFACE ${OCPGEN_GENERATED_DIR}/aircraft)
  target_link_libraries(aircraft_solver INTERFACE ocpgen::runtime)
endif()
if(TARGET ocpgen_reference AND EXISTS ${OCPGEN_GENERATED_DIR}/aircraft/aircraft_reference.cpp)
  add_executable(aircraft_reference ${OCPGEN_GENERATED_DIR}/aircraft/aircraft_reference.cpp)
  target_include_directories(aircraft_reference PRIVATE ${OCPGEN_GENERATED_DIR}/aircraft)
  target_link_libraries(aircraft_reference PRIVATE ocpgen_reference)
  ocpgen_warnings(aircraft_reference)
endif()
