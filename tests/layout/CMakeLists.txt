# The size limits of the source tree (functions <= 60 lines, runtime headers <= 400), measured by
# universal-ctags (Debian's universal-ctags, installed by scripts/install-deps.sh).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(OCPGEN_CTAGS NAMES ctags-universal ctags)
if(OCPGEN_CTAGS)
  add_test(NAME Layout.FunctionsAndRuntimeFilesWithinTheLimits
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
                   ${PROJECT_SOURCE_DIR} ${OCPGEN_CTAGS})
else()
  add_test(NAME Layout.FunctionsAndRuntimeFilesWithinTheLimits
           COMMAND ${CMAKE_COMMAND} -E echo "universal-ctags not found: run scripts/install-deps.sh")
  set_tests_properties(Layout.FunctionsAndRuntimeFilesWithinTheLimits PROPERTIES WILL_FAIL TRUE)
endif()
