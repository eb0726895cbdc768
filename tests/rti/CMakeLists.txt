foreach(test lq sqp failure closed_loop allocation)
  ocpgen_add_test(rti_${test}_test SOURCES ${test}_test.cpp LIBS ocpgen::runtime)
  target_include_directories(rti_${test}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/integrators/models)
endforeach()
