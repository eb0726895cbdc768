# Google Benchmark programs, one folder per part.
ocpgen_find_benchmark()
ocpgen_find_boost()  # bench/integrators: the adaptive reference flow
ocpgen_find_fmt()
foreach(part symbolic qp rti integrators)
  add_subdirectory(${part})
endforeach()
