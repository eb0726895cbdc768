# The options every scenario program shares (--scenarios-dir, --out, --duration) and CLI11's parse
# with this project's exit codes.
add_library(sim_command_line INTERFACE)
target_include_directories(sim_command_line INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_command_line INTERFACE CLI11::CLI11)
