ocpgen_add_test(qp_aircraft_test SOURCES aircraft_qp_test.cpp LIBS ocpgen::runtime)
