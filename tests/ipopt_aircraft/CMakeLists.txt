# The acceptance tests for correctness (issue 6): the generated solvers' full SQP against the Ipopt
# reference on the same NLP, and Ipopt's derivative checker on it. The aircraft uses the committed
# generated/aircraft and the simulator's runtime data; the cart-pole is generated at build time.
if(TARGET aircraft_solver AND TARGET flight_sim_lib)
  ocpgen_add_test(ipopt_aircraft_test SOURCES aircraft_agreement_test.cpp
                  LIBS aircraft_solver flight_sim_lib ocpgen_reference)
endif()

if(TARGET ocpgen)
  set(cartpole_dir ${CMAKE_CURRENT_BINARY_DIR}/cartpole)
  set(cartpole_files ${cartpole_dir}/cartpole_model.hpp ${cartpole_dir}/cartpole_solver.hpp
                     ${cartpole_dir}/cartpole_reference.cpp)
  add_custom_command(
    OUTPUT ${cartpole_files}
    COMMAND ocpgen generate ${PROJECT_SOURCE_DIR}/models/cartpole.ocp -o ${cartpole_dir}
    DEPENDS ocpgen ${PROJECT_SOURCE_DIR}/models/cartpole.ocp
    COMMENT "Generating the cart-pole solver")
  add_custom_target(cartpole_generated DEPENDS ${cartpole_files})
  ocpgen_add_test(ipopt_cartpole_test SOURCES cartpole_agreement_test.cpp LIBS ocpgen_reference)
  target_include_directories(ipopt_cartpole_test PRIVATE ${cartpole_dir})
  add_dependencies(ipopt_cartpole_test cartpole_generated)
endif()
