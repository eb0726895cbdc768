if(TARGET ocpgen)
  ocpgen_add_test(cli_test SOURCES cli_test.cpp ${PROJECT_SOURCE_DIR}/generator/commands/output_folder.cpp
                  ${PROJECT_SOURCE_DIR}/generator/commands/manifest.cpp LIBS ocpgen_frontend)
  target_compile_definitions(cli_test PRIVATE OCPGEN_EXE="$<TARGET_FILE:ocpgen>")
  if(TARGET ocpgen_emitters)
    target_compile_definitions(cli_test PRIVATE OCPGEN_HAVE_EMITTERS=1)
  endif()
  add_dependencies(cli_test ocpgen)
endif()
