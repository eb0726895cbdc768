# The subcommands of `ocpgen` (check, eval, generate) and what generate writes besides the
# emitted files: the output folder's checks, the manifest, the depfile.
add_library(ocpgen_commands STATIC
  check.cpp eval.cpp generate.cpp depfile.cpp load_or_report.cpp output_folder.cpp manifest.cpp)
target_link_libraries(ocpgen_commands PUBLIC ocpgen_model ocpgen_emit)
ocpgen_warnings(ocpgen_commands)
