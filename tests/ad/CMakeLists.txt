ocpgen_add_test(ad_derivative_test SOURCES derivative_test.cpp jacobian_test.cpp LIBS ocpgen_ad)
