foreach(test lq sqp curvature exact_hessian failure closed_loop allocation
             semidefinite_projection)
  ocpgen_add_test(rti_${test}_test SOURCES ${test}_test.cpp LIBS ocpgen::runtime)
  target_include_directories(rti_${test}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/integrators/models)
endforeach()
target_link_libraries(rti_allocation_test PRIVATE ocpgen_allocation_counter)
target_link_libraries(rti_semidefinite_projection_test PRIVATE ocpgen_allocation_counter)
