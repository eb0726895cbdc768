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

# The generated cart-pole (tests/CMakeLists.txt), for the exact Hessian of a generated model.
if(TARGET ocpgen_test_cartpole)
  ocpgen_add_test(ipopt_cartpole_hessian_test SOURCES cartpole_hessian_test.cpp
                  LIBS ocpgen_reference ocpgen_test_cartpole)
endif()
