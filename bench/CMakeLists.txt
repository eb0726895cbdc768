# Google Benchmark programs, one folder per part.
foreach(part symbolic qp rti integrators)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
