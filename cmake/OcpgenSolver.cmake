# A generated solver as a library: ocpgen_solver_sources lists the files `ocpgen generate` writes
# for a model, by profile; ocpgen_solver_library builds them. Used by this repository's CMake
# (generated/, tests/) and installed with the package (ocpgenConfig.cmake: ocpgen_add_solver).
#
# Profiles:
#   host     every file but the Ipopt reference program: the solver, the model's functions, the
#            host-only functions (dense ODE Jacobian, second derivatives) and the C interface.
#   firmware the solver, the model's functions and the C interface; <name>_model_host.cpp is left
#            out and OCPGEN_<NAME>_FIRMWARE defined (the model then declares no second
#            derivatives, so no curvature code and no eigensolver are compiled).
include_guard(GLOBAL)

# ocpgen_solver_sources(<name> <dir> <profile> <out_var>): the .cpp files of the profile.
function(ocpgen_solver_sources name dir profile out_var)
  set(files ${dir}/${name}_model.cpp ${dir}/${name}_solver.cpp ${dir}/${name}_solver_feedback.cpp
            ${dir}/${name}_solver_preparation.cpp ${dir}/${name}_solver_sqp.cpp
            ${dir}/${name}_solver_sqp_curvature.cpp
            ${dir}/${name}_solver_qp.cpp ${dir}/${name}_solver_qp_setup.cpp
            ${dir}/${name}_solver_qp_newton.cpp ${dir}/${name}_c_api.cpp)
  if(profile STREQUAL "host")
    list(APPEND files ${dir}/${name}_model_host.cpp)
  elseif(NOT profile STREQUAL "firmware")
    message(FATAL_ERROR "ocpgen: PROFILE must be host or firmware, not '${profile}'")
  endif()
  set(${out_var} ${files} PARENT_SCOPE)
endfunction()

# ocpgen_solver_headers(<name> <dir> <out_var>): the headers every profile has.
function(ocpgen_solver_headers name dir out_var)
  set(${out_var} ${dir}/${name}_model.hpp ${dir}/${name}_solver.hpp ${dir}/${name}_c_api.h PARENT_SCOPE)
endfunction()

# ocpgen_solver_library(<target> NAME <name> DIR <dir> [PROFILE host|firmware]): a static library
# of the generated solver in <dir>, over ocpgen::runtime; its users include <name>_solver.hpp or
# <name>_c_api.h.
function(ocpgen_solver_library target)
  cmake_parse_arguments(ARG "" "NAME;DIR;PROFILE" "" ${ARGN})
  if(NOT ARG_PROFILE)
    set(ARG_PROFILE host)
  endif()
  ocpgen_solver_sources(${ARG_NAME} ${ARG_DIR} ${ARG_PROFILE} sources)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${ARG_DIR})
  target_link_libraries(${target} PUBLIC ocpgen::runtime)
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(ARG_PROFILE STREQUAL "firmware")
    string(TOUPPER ${ARG_NAME} upper)
    target_compile_definitions(${target} PUBLIC OCPGEN_${upper}_FIRMWARE)
    target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti)
  endif()
endfunction()

# ocpgen_add_solver(<target> MODEL <file> [NAME <n>] [PRECISION double|float]
#                   [PROFILE host|firmware] [OUTPUT_DIR <dir>])
# Generates the solver of MODEL at build time into OUTPUT_DIR (default: <binary dir>/<target>;
# a folder inside the build tree is cleared first),
# again whenever the model, a file it includes or the generator changes (a depfile), and builds it
# as the static library <target> (ocpgen_solver_library). NAME is the C++ namespace and the file
# prefix (default: the model file's stem). PRECISION is the one scalar type of the generated code
# and of the runtime it instantiates (default double; docs/precision.md). The generator is the target named by
# OCPGEN_GENERATOR_TARGET (ocpgen in this repository, ocpgen::ocpgen from the package).
function(ocpgen_add_solver target)
  cmake_parse_arguments(ARG "" "MODEL;NAME;PRECISION;PROFILE;OUTPUT_DIR" "" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "ocpgen_add_solver(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_MODEL)
    message(FATAL_ERROR "ocpgen_add_solver(${target}): MODEL <file> is required")
  endif()
  if(NOT ARG_PRECISION)
    set(ARG_PRECISION double)
  elseif(NOT ARG_PRECISION MATCHES "^(double|float)$")
    message(FATAL_ERROR "ocpgen_add_solver(${target}): PRECISION must be double or float, not '${ARG_PRECISION}'")
  endif()
  if(NOT ARG_PROFILE)
    set(ARG_PROFILE host)
  endif()
  if(NOT OCPGEN_GENERATOR_TARGET OR NOT TARGET ${OCPGEN_GENERATOR_TARGET})
    message(FATAL_ERROR "ocpgen_add_solver(${target}): no generator target '${OCPGEN_GENERATOR_TARGET}'")
  endif()
  get_filename_component(model ${ARG_MODEL} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT ARG_NAME)
    get_filename_component(ARG_NAME ${model} NAME_WE)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${target})
  endif()
  get_filename_component(ARG_OUTPUT_DIR ${ARG_OUTPUT_DIR} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_BINARY_DIR})
  ocpgen_solver_sources(${ARG_NAME} ${ARG_OUTPUT_DIR} host all_sources)
  ocpgen_solver_headers(${ARG_NAME} ${ARG_OUTPUT_DIR} headers)
  set(depfile ${ARG_OUTPUT_DIR}.d)
  set(clear "")
  cmake_path(IS_PREFIX CMAKE_BINARY_DIR ${ARG_OUTPUT_DIR} NORMALIZE in_build_tree)
  if(in_build_tree)
    # A folder in the build tree is the build's own: cleared first, so one left by an ocpgen that
    # wrote no manifest (which generate needs to replace a folder) does not stop the build. A
    # folder elsewhere is left to generate's own checks.
    set(clear COMMAND ${CMAKE_COMMAND} -E rm -rf ${ARG_OUTPUT_DIR})
  endif()
  add_custom_command(
    OUTPUT ${all_sources} ${headers}
    ${clear}
    COMMAND ${OCPGEN_GENERATOR_TARGET} generate ${model} -o ${ARG_OUTPUT_DIR} --name ${ARG_NAME}
            --depfile ${depfile} --precision ${ARG_PRECISION}
    DEPENDS ${model} ${OCPGEN_GENERATOR_TARGET}
    DEPFILE ${depfile}
    COMMENT "ocpgen: generating the solver ${ARG_NAME} from ${ARG_MODEL}"
    VERBATIM)
  ocpgen_solver_library(${target} NAME ${ARG_NAME} DIR ${ARG_OUTPUT_DIR} PROFILE ${ARG_PROFILE})
endfunction()
