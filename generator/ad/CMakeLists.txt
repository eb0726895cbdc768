# Automatic differentiation on the expression graph: sparse Jacobians, Hessians, sparsity.
add_library(ocpgen_ad STATIC sparsity.cpp sweeps.cpp jacobian.cpp)
target_link_libraries(ocpgen_ad PUBLIC ocpgen_expr)
ocpgen_warnings(ocpgen_ad)
