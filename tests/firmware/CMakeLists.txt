# The committed aircraft solver as Cortex-M7 firmware (firmware/): cross-built in its own folder
# by firmware/CMakeLists.txt, run under QEMU's mps2-an500 with semihosting, its controls compared
# with the host twin's; the image checked for heap, exception and RTTI support; its worst-case
# stack from the compiler's stack usage and call graph. Skipped (with a message) without the
# cross compiler, QEMU or Python.
# Host test: the solver's memory part by part (the table in docs/firmware.md).
if(TARGET aircraft_solver)
  ocpgen_add_test(firmware_solver_memory_test SOURCES solver_memory_test.cpp LIBS aircraft_solver)
endif()

find_program(OCPGEN_ARM_GXX arm-none-eabi-g++)
find_program(OCPGEN_ARM_NM arm-none-eabi-nm)
find_program(OCPGEN_ARM_READELF arm-none-eabi-readelf)
find_program(OCPGEN_ARM_SIZE arm-none-eabi-size)
find_program(OCPGEN_QEMU_ARM qemu-system-arm)
find_package(Python3 COMPONENTS Interpreter)
if(NOT OCPGEN_ARM_GXX OR NOT OCPGEN_ARM_NM OR NOT OCPGEN_QEMU_ARM OR NOT Python3_Interpreter_FOUND
   OR NOT TARGET aircraft_solver)
  message(STATUS "Firmware tests skipped: need arm-none-eabi-g++, qemu-system-arm, Python 3")
  return()
endif()

include(ExternalProject)
set(image_dir ${CMAKE_CURRENT_BINARY_DIR}/image)
# The cart-pole that tests/CMakeLists.txt generates at build time is the image's second solver.
set(cartpole_args "")
set(cartpole_depends "")
if(TARGET ocpgen_test_cartpole)
  set(cartpole_args -DOCPGEN_CARTPOLE_DIR=${PROJECT_BINARY_DIR}/tests/cartpole)
  set(cartpole_depends DEPENDS ocpgen_test_cartpole)
endif()
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET eigen_include 0 eigen_include)
# No compiler launcher here: the stack check reads the compiler's -fcallgraph-info files, which
# ccache does not restore on a cache hit.
# The float aircraft that tests/generated generates at build time (PRECISION float) is the float
# image's solver.
# On by default: the float image adds 97 s of build on two cores (uncached; the cross builds have no
# ccache) and a few seconds of tests (docs/firmware.md, "Float").
option(OCPGEN_FIRMWARE_FLOAT "Cross-build and test the float aircraft image" ON)
set(float_args "")
if(OCPGEN_FIRMWARE_FLOAT AND TARGET aircraft_float_solver)
  set(float_args -DOCPGEN_AIRCRAFT_FLOAT_DIR=${PROJECT_BINARY_DIR}/tests/generated/aircraft_float_solver)
  list(APPEND cartpole_depends aircraft_float_solver)
  if(NOT cartpole_depends MATCHES "^DEPENDS")
    list(PREPEND cartpole_depends DEPENDS)
  endif()
endif()
ExternalProject_Add(ocpgen_firmware_image
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/firmware
  BINARY_DIR ${image_dir}
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/firmware/arm-none-eabi.cmake
             -DCMAKE_BUILD_TYPE=Release -DEIGEN3_INCLUDE_DIR=${eigen_include}
             -DOCPGEN_GENERATED_DIR=${OCPGEN_GENERATED_DIR} ${cartpole_args} ${float_args}
  ${cartpole_depends}
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")
set(image ${image_dir}/aircraft_steps.elf)
set(objects ${image_dir}/CMakeFiles/aircraft_steps.dir ${image_dir}/CMakeFiles/aircraft_firmware.dir)

# An image of the steps and its checks: the same steps on the host (portable flags, as
# tests/generated) built from host_steps.cpp against SOLVER; the image free of heap, exception
# and RTTI support; u0 under QEMU equal to the host's (to TOLERANCE when given); the default
# path's worst-case stack over STACK_OBJECTS within 8 KB.
function(add_firmware_steps_checks)
  cmake_parse_arguments(arg "" "IMAGE;HOST;SOLVER;TOLERANCE;SYMBOLS_TEST;QEMU_TEST;STACK_TEST"
                        "DEFINITIONS;STACK_OBJECTS" ${ARGN})
  add_executable(${arg_HOST} host_steps.cpp)
  target_include_directories(${arg_HOST} PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
  if(arg_DEFINITIONS)
    target_compile_definitions(${arg_HOST} PRIVATE ${arg_DEFINITIONS})
  endif()
  target_link_libraries(${arg_HOST} PRIVATE ${arg_SOLVER})
  target_compile_options(${arg_HOST} PRIVATE -fno-exceptions -fno-rtti)
  ocpgen_warnings(${arg_HOST})
  set(tolerance)
  if(arg_TOLERANCE)
    set(tolerance --tolerance ${arg_TOLERANCE})
  endif()
  add_test(NAME ${arg_SYMBOLS_TEST}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/image_symbols.py
            --nm ${OCPGEN_ARM_NM} --readelf ${OCPGEN_ARM_READELF} --objects ${image_dir}/CMakeFiles ${arg_IMAGE})
  add_test(NAME ${arg_QEMU_TEST}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_qemu.py
            --qemu ${OCPGEN_QEMU_ARM} --image ${arg_IMAGE} --host $<TARGET_FILE:${arg_HOST}>
            --size ${OCPGEN_ARM_SIZE} ${tolerance})
  add_test(NAME ${arg_STACK_TEST}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/worst_stack.py
            --limit 8192 ${arg_STACK_OBJECTS})
  set_tests_properties(${arg_QEMU_TEST} PROPERTIES TIMEOUT 300)
endfunction()

add_firmware_steps_checks(IMAGE ${image} HOST firmware_host_steps SOLVER aircraft_solver
  SYMBOLS_TEST firmware_image_has_no_heap_exceptions_or_rtti
  QEMU_TEST firmware_qemu_controls_match_host
  STACK_TEST firmware_default_path_stack_within_8k STACK_OBJECTS ${objects})

# The float image (single-precision FPU) against the host's float build of the same steps, to
# float's tolerance; the same link-time and stack checks as the double image.
if(OCPGEN_FIRMWARE_FLOAT AND TARGET aircraft_float_solver)
  add_firmware_steps_checks(IMAGE ${image_dir}/aircraft_float_steps.elf HOST firmware_host_float_steps
    SOLVER aircraft_float_solver TOLERANCE 1e-3
    DEFINITIONS OCPGEN_STEPS_SOLVER=aircraft_f [[OCPGEN_STEPS_HEADER="aircraft_f_solver.hpp"]]
    SYMBOLS_TEST firmware_float_image_has_no_heap_exceptions_or_rtti
    QEMU_TEST firmware_qemu_float_controls_match_host_float
    STACK_TEST firmware_float_default_path_stack_within_8k
    STACK_OBJECTS ${image_dir}/CMakeFiles/aircraft_float_steps.dir ${image_dir}/CMakeFiles/aircraft_f_firmware.dir)
endif()

# The aircraft and the cart-pole in one image through their C interfaces (firmware/two_solvers_main.c),
# against the same C program on the host.
if(TARGET ocpgen_test_cartpole AND TARGET aircraft_solver_firmware)
  set(two_solvers ${image_dir}/two_solvers.elf)
  add_executable(firmware_host_two_solvers ${PROJECT_SOURCE_DIR}/firmware/two_solvers_main.c host_text_output.c)
  set_target_properties(firmware_host_two_solvers PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_include_directories(firmware_host_two_solvers PRIVATE ${PROJECT_SOURCE_DIR}/firmware)
  target_link_libraries(firmware_host_two_solvers PRIVATE aircraft_solver_firmware ocpgen_test_cartpole)
  target_compile_options(firmware_host_two_solvers PRIVATE -Wall -Wextra -pedantic -Werror)
  add_test(NAME firmware_two_solvers_image_has_no_heap_exceptions_or_rtti
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/image_symbols.py
            --nm ${OCPGEN_ARM_NM} --readelf ${OCPGEN_ARM_READELF} --objects ${image_dir}/CMakeFiles ${two_solvers})
  add_test(NAME firmware_qemu_two_solvers_match_host
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_qemu.py
            --qemu ${OCPGEN_QEMU_ARM} --image ${two_solvers} --host $<TARGET_FILE:firmware_host_two_solvers>
            --size ${OCPGEN_ARM_SIZE})
  set_tests_properties(firmware_qemu_two_solvers_match_host PROPERTIES TIMEOUT 300)
endif()
