# The scalar expression graph (hash-consed nodes, the op table, the language's built-ins),
# matrices of expressions and the evaluator. Headers are included as "expr/...", "ad/...", ...
# from generator/, which every generator library's users get through this one.
ocpgen_find_fmt()
add_library(ocpgen_expr STATIC op_table.cpp graph.cpp functions.cpp matrix.cpp evaluator.cpp)
target_include_directories(ocpgen_expr PUBLIC ${PROJECT_SOURCE_DIR}/generator)
target_link_libraries(ocpgen_expr PUBLIC fmt::fmt)
ocpgen_warnings(ocpgen_expr)
