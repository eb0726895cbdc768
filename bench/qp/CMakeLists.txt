add_executable(qp_bench riccati_ipm_bench.cpp)
target_include_directories(qp_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/qp)
target_link_libraries(qp_bench PRIVATE ocpgen::runtime benchmark::benchmark)
target_compile_definitions(qp_bench PRIVATE OCPGEN_SHARED_DIR="${OCPGEN_SHARED_DIR}")
target_compile_options(qp_bench PRIVATE -O3 -march=native)
ocpgen_warnings(qp_bench)
# GCC 12 reports its own _mm512_undefined_pd() in avx512fintrin.h as (maybe-)uninitialized once
# Eigen's AVX-512 kernels are inlined; the warning is a false positive of the compiler.
target_compile_options(qp_bench PRIVATE -Wno-maybe-uninitialized -Wno-uninitialized)
