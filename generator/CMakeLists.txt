# The ocpgen program (host C++: may allocate and throw), one library per folder, each linking the
# folders it uses: expr <- ad <- ocp <- model (the model language), emit (the generated files, from
# expr, ad, ocp and templates/), commands (the subcommands, from model and emit); ocpgen is the
# command line over commands.
add_subdirectory(expr)
add_subdirectory(ad)
add_subdirectory(ocp)
add_subdirectory(model)
add_subdirectory(emit)
add_subdirectory(commands)

ocpgen_find_cli11()
add_executable(ocpgen main.cpp)
target_link_libraries(ocpgen PRIVATE ocpgen_commands CLI11::CLI11)
target_compile_definitions(ocpgen PRIVATE OCPGEN_VERSION="${PROJECT_VERSION}")
ocpgen_warnings(ocpgen)
