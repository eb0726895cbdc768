# The programs that fly and measure the generated solver are built for the machine they run on:
# the QP's fixed-size product kernels are written for AVX-512's 32 vector registers (docs/qp.md)
# and gain little under the compiler's portable default (SSE2). A firmware build chooses its own
# target flags; the tests' firmware build of the generated solver (tests/generated) and every other
# target keep the portable default, so the warnings are checked there without exception.
option(OCPGEN_NATIVE_ARCH "Build the flight controller and the benchmarks with -march=native" ${PROJECT_IS_TOP_LEVEL})

# A library passes the flags on to whatever links it: every translation unit that instantiates the
# solver's inline code must see the same instruction set and Eigen alignment (one definition rule:
# the linker keeps one copy; measured, rti_vs_nmpc crashed when its own files were portable).
function(ocpgen_native_arch target)
  if(NOT OCPGEN_NATIVE_ARCH)
    return()
  endif()
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "EXECUTABLE")
    set(scope PRIVATE)
  endif()
  target_compile_options(${target} ${scope} -march=native)
  # GCC 12.0-12.2 reports the self-initialised `__Y = __Y` of its own _mm512_undefined_pd()
  # (avx512fintrin.h) as uninitialized once Eigen's AVX-512 reductions are inlined: a false
  # positive inside the compiler's header, fixed in 12.3.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
    target_compile_options(${target} ${scope} -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
endfunction()
