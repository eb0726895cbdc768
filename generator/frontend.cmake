# ocpgen_frontend: the model language (lexer, parser, checker and lowering to ocp::Problem) and the
# problem summary; ocpgen: the command-line program on top of it.
set(OCPGEN_FRONTEND_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/model/diagnostics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/cpp_names.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/lexer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/parser.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/values.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/lower.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/lower_statements.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/lower_constraints.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/load.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ocp/dependence.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ocp/summary.cpp)
set(OCPGEN_CLI_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/check.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/eval.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/generate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/load_or_report.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/output_folder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/manifest.cpp)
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
  # The front end is compiled into the fuzzer itself, so its coverage guides the search.
  add_executable(ocpgen_fuzz_parser ${CMAKE_CURRENT_SOURCE_DIR}/model/fuzz_parser.cpp ${OCPGEN_FRONTEND_SOURCES})
  target_include_directories(ocpgen_fuzz_parser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(ocpgen_fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(ocpgen_fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(ocpgen_fuzz_parser PRIVATE ocpgen_symbolic fmt::fmt)
  ocpgen_warnings(ocpgen_fuzz_parser)
  if(OCPGEN_BUILD_TESTS)
    # A short bounded run. New inputs go to the first folder (in the build tree); the models and
    # the corpus of bad models seed it.
    set(OCPGEN_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
    file(MAKE_DIRECTORY ${OCPGEN_FUZZ_CORPUS})
    add_test(NAME model_parser_fuzz
             COMMAND ocpgen_fuzz_parser -max_total_time=30 -max_len=4096 -timeout=10
                     ${OCPGEN_FUZZ_CORPUS} ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/tests/model/bad)
  endif()
endif()
