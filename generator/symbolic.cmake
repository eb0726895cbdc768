# ocpgen_symbolic: expression graph (expr/), automatic differentiation (ad/), straight-line C++
# emission and the Model emitter (emit/), with every templates/*.mustache embedded at build time.
set(OCPGEN_TEMPLATE_DIR ${PROJECT_SOURCE_DIR}/templates)
file(GLOB OCPGEN_TEMPLATES CONFIGURE_DEPENDS ${OCPGEN_TEMPLATE_DIR}/*.mustache)
set(OCPGEN_EMBEDDED_TEMPLATES ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
add_custom_command(
  OUTPUT ${OCPGEN_EMBEDDED_TEMPLATES}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${OCPGEN_EMBEDDED_TEMPLATES} -DTEMPLATE_DIR=${OCPGEN_TEMPLATE_DIR}
          -P ${CMAKE_CURRENT_LIST_DIR}/emit/embed_templates.cmake
  DEPENDS ${OCPGEN_TEMPLATES} ${CMAKE_CURRENT_LIST_DIR}/emit/embed_templates.cmake
  COMMENT "Embedding templates/*.mustache")

add_library(ocpgen_symbolic STATIC
  ${CMAKE_CURRENT_LIST_DIR}/expr/op_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/expr/graph.cpp
  ${CMAKE_CURRENT_LIST_DIR}/expr/functions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/expr/matrix.cpp
  ${CMAKE_CURRENT_LIST_DIR}/expr/evaluator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ad/sparsity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ad/sweeps.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ad/jacobian.cpp
  ${CMAKE_CURRENT_LIST_DIR}/emit/cpp_function.cpp
  ${CMAKE_CURRENT_LIST_DIR}/emit/template_renderer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/emit/names.cpp
  ${CMAKE_CURRENT_LIST_DIR}/emit/model_emitter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/emit/model_types.cpp
  ${OCPGEN_EMBEDDED_TEMPLATES})
target_include_directories(ocpgen_symbolic PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(ocpgen_symbolic PUBLIC fmt::fmt kainjow_mustache)
ocpgen_warnings(ocpgen_symbolic)
