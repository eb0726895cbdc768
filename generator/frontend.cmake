# ocpgen_frontend: the model language (lexer, parser, checker and lowering to ocp::Problem) and the
# problem summary; ocpgen: the command-line program on top of it.
set(OCPGEN_FRONTEND_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/model/diagnostics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/lexer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/parser.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/values.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/lower.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/lower_statements.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/load.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ocp/dependence.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ocp/summary.cpp)
set(OCPGEN_CLI_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/check.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/eval.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/generate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/load_or_report.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/output_folder.cpp)
set(OCPGEN_FRONTEND_COMPLETE TRUE)
foreach(source ${OCPGEN_FRONTEND_SOURCES} ${OCPGEN_CLI_SOURCES})
  if(NOT EXISTS ${source})
    set(OCPGEN_FRONTEND_COMPLETE FALSE)
  endif()
endforeach()
if(OCPGEN_FRONTEND_COMPLETE)
add_library(ocpgen_frontend STATIC ${OCPGEN_FRONTEND_SOURCES})
target_include_directories(ocpgen_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ocpgen_frontend PUBLIC ocpgen_symbolic fmt::fmt)
ocpgen_warnings(ocpgen_frontend)

add_executable(ocpgen ${OCPGEN_CLI_SOURCES})
target_link_libraries(ocpgen PRIVATE ocpgen_frontend CLI11::CLI11)
target_compile_definitions(ocpgen PRIVATE OCPGEN_VERSION="${PROJECT_VERSION}")
if(TARGET ocpgen_emitters)
  target_link_libraries(ocpgen PRIVATE ocpgen_emitters)
  target_compile_definitions(ocpgen PRIVATE OCPGEN_HAVE_EMITTERS=1)
endif()
ocpgen_warnings(ocpgen)

# libFuzzer target for the parser (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DOCPGEN_FUZZ=ON
option(OCPGEN_FUZZ "Build the libFuzzer target of the model parser (needs clang)" OFF)
if(OCPGEN_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(ocpgen_fuzz_parser ${CMAKE_CURRENT_SOURCE_DIR}/model/fuzz_parser.cpp)
  target_compile_options(ocpgen_fuzz_parser PRIVATE -fsanitize=fuzzer,address)
  target_link_options(ocpgen_fuzz_parser PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(ocpgen_fuzz_parser PRIVATE ocpgen_frontend)
endif()
endif()
