# The emitter's output is compiled inside the suite: generate_test_sources writes C++ at build
# time, and emit_compiled_test includes it with warnings as errors and checks it against the graph
# evaluator.
add_library(emit_test_support STATIC aircraft_ode.cpp test_functions.cpp)
target_link_libraries(emit_test_support PUBLIC ocpgen_emit)
target_include_directories(emit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
ocpgen_warnings(emit_test_support)

add_executable(generate_test_sources generate_test_sources.cpp)
target_link_libraries(generate_test_sources PRIVATE emit_test_support)
ocpgen_warnings(generate_test_sources)

set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated_dir})
# The emitted model is a header and its two source files (the firmware functions, the host-only ones).
set(emitted_model_sources ${generated_dir}/aircraft_test_model.cpp ${generated_dir}/aircraft_test_model_host.cpp)
add_custom_command(
  OUTPUT ${generated_dir}/emitted_test_functions.hpp ${generated_dir}/aircraft_test_model.hpp
         ${emitted_model_sources}
  COMMAND generate_test_sources ${generated_dir}
  DEPENDS generate_test_sources
  COMMENT "Emitting the C++ the emit tests compile")
add_custom_target(emit_test_generated DEPENDS ${generated_dir}/emitted_test_functions.hpp ${generated_dir}/aircraft_test_model.hpp)

ocpgen_add_test(emit_compiled_test SOURCES compiled_test.cpp model_test.cpp aircraft_trim_test.cpp
  ${emitted_model_sources} LIBS emit_test_support ocpgen::runtime)
target_include_directories(emit_compiled_test PRIVATE ${generated_dir})
add_dependencies(emit_compiled_test emit_test_generated)

ocpgen_add_test(emit_text_test SOURCES cpp_function_test.cpp template_renderer_test.cpp LIBS emit_test_support)

# The committed aircraft model's value-only functions, Jacobian patterns, NodeData and
# SoftRowIndex, against its full functions and the model file.
if(TARGET aircraft_solver)
  ocpgen_add_test(emit_aircraft_model_api_test SOURCES aircraft_model_api_test.cpp
    LIBS aircraft_solver ocpgen_model)
endif()
