# The Ipopt reference for any Model (host only: allocates, throws). Templates live in the headers;
# the library holds what does not depend on the model: the Ipopt session and the input readers.
ocpgen_find_ipopt()
ocpgen_find_fmt()
ocpgen_find_cli11()
add_library(ocpgen_reference STATIC
  src/input_files.cpp
  src/ipopt_session.cpp)
target_include_directories(ocpgen_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ocpgen_reference PUBLIC ocpgen::runtime PkgConfig::IPOPT fmt::fmt CLI11::CLI11)
ocpgen_warnings(ocpgen_reference)
