ocpgen_add_test(integrator_sensitivity_test SOURCES sensitivity_test.cpp sparsity_test.cpp LIBS ocpgen::runtime)
target_include_directories(integrator_sensitivity_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/models)
ocpgen_add_test(integrator_order_test SOURCES order_test.cpp LIBS ocpgen::runtime)
target_include_directories(integrator_order_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/models)
ocpgen_add_test(integrator_stiffness_test SOURCES stiffness_test.cpp tableau_test.cpp fixed_lu_test.cpp LIBS ocpgen::runtime)
target_include_directories(integrator_stiffness_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/models)
# The call-history regression on the committed generated aircraft model (docs/integrators.md).
if(TARGET aircraft_solver)
  ocpgen_add_test(integrator_history_test SOURCES history_test.cpp LIBS aircraft_solver)
endif()
ocpgen_add_test(integrator_second_derivatives_test SOURCES second_derivatives_test.cpp LIBS ocpgen::runtime)
target_include_directories(integrator_second_derivatives_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/ipopt/models
                           ${PROJECT_SOURCE_DIR}/tests/support)
