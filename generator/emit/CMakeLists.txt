# Every file `ocpgen generate` writes: expressions as straight-line C++, the Model, the typed
# solver wrapper, the C interface and the Ipopt reference program, each an emitter filling a
# template's context; templates/*.mustache are embedded at build time.
ocpgen_find_mustache()
set(template_dir ${PROJECT_SOURCE_DIR}/templates)
file(GLOB templates CONFIGURE_DEPENDS ${template_dir}/*.mustache)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} -DTEMPLATE_DIR=${template_dir}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  DEPENDS ${templates} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  COMMENT "Embedding templates/*.mustache")

add_library(ocpgen_emit STATIC
  cpp_function.cpp template_renderer.cpp names.cpp model_emitter.cpp model_types.cpp solver_emitter.cpp
  c_api_emitter.cpp reference_emitter.cpp emit_all.cpp ${embedded})
target_link_libraries(ocpgen_emit PUBLIC ocpgen_ocp kainjow_mustache)
ocpgen_warnings(ocpgen_emit)
