# The Ipopt reference on hand-written models (models/): a linear-quadratic one with a closed-form
# optimum and a nonlinear pendulum swing-up with bounds, hard and soft rows. sqp_agreement also
# compiles the runtime RtiSolver against the reference.
foreach(name lq_optimum derivative_check pendulum_solution hessian exact_hessian solve_main sqp_agreement)
  ocpgen_add_test(ipopt_${name}_test SOURCES ${name}_test.cpp LIBS ocpgen_reference)
endforeach()

# A stand-in for the generator's <name>_reference.cpp, run as a program by the solve_main test.
add_executable(pendulum_reference pendulum_reference.cpp)
target_link_libraries(pendulum_reference PRIVATE ocpgen_reference)
target_include_directories(pendulum_reference PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
ocpgen_warnings(pendulum_reference)
add_dependencies(ipopt_solve_main_test pendulum_reference)

# The cart-pole of models/cartpole.ocp, generated here with its second derivatives, for the exact
# Hessian (tests/ipopt_aircraft generates its own copy for the agreement tests).
if(TARGET ocpgen)
  set(cartpole_dir ${CMAKE_CURRENT_BINARY_DIR}/cartpole)
  set(cartpole_files ${cartpole_dir}/cartpole_model.hpp ${cartpole_dir}/cartpole_solver.hpp
                     ${cartpole_dir}/cartpole_reference.cpp)
  add_custom_command(
    OUTPUT ${cartpole_files}
    COMMAND ocpgen generate ${PROJECT_SOURCE_DIR}/models/cartpole.ocp -o ${cartpole_dir}
    DEPENDS ocpgen ${PROJECT_SOURCE_DIR}/models/cartpole.ocp
    COMMENT "Generating the cart-pole solver for the exact Hessian tests")
  add_custom_target(ipopt_cartpole_generated DEPENDS ${cartpole_files})
  ocpgen_add_test(ipopt_cartpole_hessian_test SOURCES cartpole_hessian_test.cpp LIBS ocpgen_reference)
  target_include_directories(ipopt_cartpole_hessian_test PRIVATE ${cartpole_dir})
  add_dependencies(ipopt_cartpole_hessian_test ipopt_cartpole_generated)
endif()
