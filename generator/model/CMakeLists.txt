# The model language: lexer, parser, checks with file:line:column diagnostics, lowering to
# ocp::Problem.
add_library(ocpgen_model STATIC
  diagnostics.cpp cpp_names.cpp lexer.cpp parser.cpp values.cpp lower.cpp lower_statements.cpp
  lower_constraints.cpp load.cpp)
target_link_libraries(ocpgen_model PUBLIC ocpgen_ocp)
ocpgen_warnings(ocpgen_model)

# libFuzzer target for the parser (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DOCPGEN_FUZZ=ON
option(OCPGEN_FUZZ "Build the libFuzzer target of the model parser (needs clang)" OFF)
if(OCPGEN_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The front end's libraries are instrumented for coverage, which guides the search; whatever
  # links them then needs the sanitizers' runtimes.
  foreach(library ocpgen_model ocpgen_ocp)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
    target_link_options(${library} INTERFACE -fsanitize=address,undefined)
  endforeach()
  add_executable(ocpgen_fuzz_parser fuzz_parser.cpp)
  target_compile_options(ocpgen_fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(ocpgen_fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(ocpgen_fuzz_parser PRIVATE ocpgen_model)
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
