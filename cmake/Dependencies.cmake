# Every dependency comes from Debian's packages (scripts/install-deps.sh installs them). Each part
# finds what it needs in its own CMakeLists.txt through these macros, so a project that takes only
# the runtime needs only Eigen. Imported targets are global: a library's users in other folders
# see the targets it links. Calling a macro again is harmless.
macro(ocpgen_find_eigen)
  if(NOT TARGET Eigen3::Eigen)
    find_package(Eigen3 3.4 REQUIRED NO_MODULE GLOBAL)
  endif()
endmacro()

# fmt: numbers printed exactly, messages.
macro(ocpgen_find_fmt)
  if(NOT TARGET fmt::fmt)
    find_package(fmt REQUIRED GLOBAL)
  endif()
endmacro()

macro(ocpgen_find_cli11)
  if(NOT TARGET CLI11::CLI11)
    find_package(CLI11 CONFIG REQUIRED GLOBAL)
  endif()
endmacro()

# kainjow Mustache, header-only: the templates.
macro(ocpgen_find_mustache)
  if(NOT TARGET kainjow_mustache)
    find_path(KAINJOW_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
    add_library(kainjow_mustache INTERFACE)
    target_include_directories(kainjow_mustache SYSTEM INTERFACE ${KAINJOW_MUSTACHE_INCLUDE_DIR})
  endif()
endmacro()

# Debian's Ipopt 3.11 through pkg-config.
macro(ocpgen_find_ipopt)
  if(NOT TARGET PkgConfig::IPOPT)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
  endif()
endmacro()

# Boost.Odeint, header-only: the scenario simulator's plant and the integrator study's reference.
macro(ocpgen_find_boost)
  if(NOT TARGET Boost::boost)
    find_package(Boost 1.74 REQUIRED GLOBAL)
  endif()
endmacro()

macro(ocpgen_find_example_dependencies)
  ocpgen_find_boost()
  ocpgen_find_fmt()
  ocpgen_find_cli11()
endmacro()

macro(ocpgen_find_gtest)
  if(NOT TARGET GTest::gtest)
    find_package(GTest REQUIRED GLOBAL)
  endif()
  include(GoogleTest)
endmacro()

macro(ocpgen_find_benchmark)
  if(NOT TARGET benchmark::benchmark)
    find_package(benchmark REQUIRED GLOBAL)
  endif()
endmacro()
