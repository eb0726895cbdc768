# Every dependency comes from Debian's packages (scripts/install-deps.sh installs them). Each part
# finds only what it needs, so a project that takes only the runtime needs only Eigen.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The generator: fmt (exact numbers), CLI11 (the command line), kainjow Mustache (templates).
macro(ocpgen_find_generator_dependencies)
  find_package(fmt REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
  find_path(KAINJOW_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
  if(NOT TARGET kainjow_mustache)
    add_library(kainjow_mustache INTERFACE)
    target_include_directories(kainjow_mustache SYSTEM INTERFACE ${KAINJOW_MUSTACHE_INCLUDE_DIR})
  endif()
endmacro()

# The Ipopt reference (Debian's Ipopt 3.11 through pkg-config).
macro(ocpgen_find_reference_dependencies)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endmacro()

# The scenario simulator: Boost.Odeint for the plant.
macro(ocpgen_find_example_dependencies)
  find_package(Boost 1.74 REQUIRED)
endmacro()

macro(ocpgen_find_test_dependencies)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endmacro()

macro(ocpgen_find_bench_dependencies)
  find_package(benchmark REQUIRED)
endmacro()
