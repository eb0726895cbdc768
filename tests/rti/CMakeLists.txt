foreach(test lq sqp curvature exact_hessian failure closed_loop allocation
             semidefinite_projection nlp_layer advanced_step qp_warm_start)
  ocpgen_add_test(rti_${test}_test SOURCES ${test}_test.cpp LIBS ocpgen::runtime)
  target_include_directories(rti_${test}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/integrators/models)
endforeach()
target_link_libraries(rti_allocation_test PRIVATE ocpgen_allocation_counter)
target_link_libraries(rti_semidefinite_projection_test PRIVATE ocpgen_allocation_counter)
target_link_libraries(rti_advanced_step_test PRIVATE ocpgen_allocation_counter)
# Every header of the NLP layer and of the two solvers compiles on its own.
set(standalone_sources)
foreach(header nlp/clock nlp/evaluation nlp/hessian nlp/iterate nlp/kkt_residual nlp/linearisation
               nlp/model_curvature nlp/ocp_nlp nlp/regularisation nlp/state rti/rti_options rti/advanced_step rti/qp_warm_start rti/rti_solver
               rti/rti_with_sqp sqp/merit sqp/second_order_correction sqp/sqp_options sqp/sqp_solver
               integrators/settled integrators/second_derivatives)
  string(REPLACE "/" "_" stem ${header})
  set(source ${CMAKE_CURRENT_BINARY_DIR}/standalone_${stem}.cpp)
  file(WRITE ${source} "#include \"ocpgen/${header}.hpp\"\n")
  list(APPEND standalone_sources ${source})
endforeach()
add_library(rti_standalone_headers OBJECT ${standalone_sources})
target_link_libraries(rti_standalone_headers PRIVATE ocpgen::runtime)
target_sources(rti_nlp_layer_test PRIVATE $<TARGET_OBJECTS:rti_standalone_headers>)
