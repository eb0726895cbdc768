# Header-only firmware runtime: no heap, no exceptions, no I/O, sizes fixed at compile time.
add_library(ocpgen_runtime INTERFACE)
add_library(ocpgen::runtime ALIAS ocpgen_runtime)
target_include_directories(ocpgen_runtime INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpgen_runtime INTERFACE Eigen3::Eigen)
