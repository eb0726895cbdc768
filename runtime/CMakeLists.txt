# Header-only firmware runtime: no heap, no exceptions, no I/O, sizes fixed at compile time. Its only
# dependency is Eigen.
ocpgen_find_eigen()
add_library(ocpgen_runtime INTERFACE)
add_library(ocpgen::runtime ALIAS ocpgen_runtime)
set_target_properties(ocpgen_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(ocpgen_runtime INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(ocpgen_runtime INTERFACE cxx_std_20)
target_link_libraries(ocpgen_runtime INTERFACE Eigen3::Eigen)
