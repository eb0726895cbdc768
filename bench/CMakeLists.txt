# Google Benchmark programs: ocpgen_bench (the figures of docs/performance.md) and one folder per
# part for its studies.
ocpgen_find_benchmark()
ocpgen_find_boost()  # bench/integrators: the adaptive reference flow
ocpgen_find_fmt()
foreach(part symbolic qp rti integrators ocpgen_bench hpipm)
  add_subdirectory(${part})
endforeach()
