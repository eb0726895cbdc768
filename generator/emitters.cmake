# ocpgen_emitters: every artefact `ocpgen generate` writes (the model from ocpgen_symbolic, the
# typed solver wrapper, the C interface, the Ipopt reference program), gathered by emit_all.
add_library(ocpgen_emitters STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/emit/solver_emitter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/emit/c_api_emitter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/emit/reference_emitter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/emit/emit_all.cpp)
target_link_libraries(ocpgen_emitters PUBLIC ocpgen_symbolic)
ocpgen_warnings(ocpgen_emitters)
