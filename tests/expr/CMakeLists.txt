ocpgen_add_test(expr_graph_test SOURCES graph_test.cpp matrix_test.cpp LIBS ocpgen_expr)
