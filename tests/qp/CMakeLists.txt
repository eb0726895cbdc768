ocpgen_add_test(qp_aircraft_test SOURCES aircraft_qp_test.cpp LIBS ocpgen::runtime)
ocpgen_add_test(qp_ipopt_comparison_test SOURCES ipopt_comparison_test.cpp ipopt_qp.cpp
                LIBS ocpgen::runtime PkgConfig::IPOPT)
ocpgen_add_test(qp_failure_modes_test SOURCES failure_modes_test.cpp LIBS ocpgen::runtime)
ocpgen_add_test(qp_aircraft_rti_test SOURCES aircraft_rti_qp_test.cpp ipopt_qp.cpp
                LIBS ocpgen::runtime PkgConfig::IPOPT)
ocpgen_add_test(qp_no_allocation_test SOURCES no_allocation_test.cpp
                LIBS ocpgen::runtime ocpgen_allocation_counter)
ocpgen_add_test(qp_infeasibility_test SOURCES infeasibility_test.cpp LIBS ocpgen::runtime)
ocpgen_add_test(qp_residual_test SOURCES ocp_qp_residual_test.cpp LIBS ocpgen::runtime)
ocpgen_add_test(qp_packed_symmetric_test SOURCES packed_symmetric_test.cpp LIBS ocpgen::runtime)
# The float instantiation of the QP solver on the aircraft dumps, against double; -Wdouble-promotion
# proves no float operand is widened to double on the way (docs/precision.md).
ocpgen_add_test(qp_float_precision_test SOURCES float_precision_test.cpp LIBS ocpgen::runtime)
target_compile_options(qp_float_precision_test PRIVATE -Wdouble-promotion)
ocpgen_add_test(qp_partial_condensing_test SOURCES partial_condensing_test.cpp
                LIBS ocpgen::runtime ocpgen_allocation_counter)
# Iterative refinement of the float solver's Newton step: a stalled float QP converges with it.
ocpgen_add_test(qp_float_refinement_test SOURCES float_refinement_test.cpp LIBS ocpgen::runtime)
target_compile_options(qp_float_refinement_test PRIVATE -Wdouble-promotion)
