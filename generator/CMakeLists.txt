# The ocpgen program (host C++: may allocate and throw).
# symbolic.cmake: expression graph, AD, C++ emission (library ocpgen_symbolic)
# frontend.cmake: model language, checked problem, CLI (library ocpgen_frontend, program ocpgen)
# emitters.cmake: the generated artefacts (solver, Ipopt reference), linked into ocpgen
foreach(part symbolic emitters frontend)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
