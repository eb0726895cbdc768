# The acceptance tests for correctness: the generated solvers' full SQP against the Ipopt
# reference on the same NLP, and Ipopt's derivative checker on it. The aircraft uses the committed
# generated/aircraft and the simulator's runtime data; the cart-pole is generated at build time.
if(TARGET aircraft_solver AND TARGET sim_run)
  ocpgen_add_test(ipopt_aircraft_test SOURCES aircraft_agreement_test.cpp
                  LIBS aircraft_solver sim_run ocpgen_reference)
endif()

if(TARGET ocpgen_test_cartpole)
  ocpgen_add_test(ipopt_cartpole_test SOURCES cartpole_agreement_test.cpp
                  LIBS ocpgen_reference ocpgen_test_cartpole)
endif()
