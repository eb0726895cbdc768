# The commands printed in README.md and docs/ run from a checkout as shown: programs by their path in
# this build tree, no folders outside the repository. Runs after the build, so every program exists.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME DocsCommands.RunFromACheckout
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_commands.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
