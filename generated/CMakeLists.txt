# The committed generated solvers, each an interface library over the runtime.
# OCPGEN_GENERATED_DIR may point at a fresh generation instead of this folder.
set(OCPGEN_GENERATED_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE PATH "Folder holding the generated solvers")
if(EXISTS ${OCPGEN_GENERATED_DIR}/aircraft/aircraft_solver.hpp)
  add_library(aircraft_solver INTERFACE)
  target_include_directories(aircraft_solver INTERFACE ${OCPGEN_GENERATED_DIR}/aircraft)
  target_link_libraries(aircraft_solver INTERFACE ocpgen::runtime)
endif()
