# The instruction set the whole build is compiled for: one choice, made once (as BLASFEO's
# TARGET), applied to every target of this project. It has to be one: the runtime is header-only,
# so every translation unit that includes it compiles its own copy of the solver's inline
# functions, the linker keeps one of the copies, and a program whose files disagree on the
# instruction set or on Eigen's alignment runs code built for the other (a one-definition-rule
# violation that can crash). docs/building.md lists the choices and what each is for.
#   native   -march=native: this machine's instruction set (the timings in README.md and docs/)
#   avx512   -march=x86-64-v4: AVX-512
#   avx2     -march=x86-64-v3: AVX2 and FMA
#   sse2     -march=x86-64: the x86-64 baseline, which valgrind runs
#   generic  no -march: the compiler's default (SSE2 on x86-64), for any architecture; the default
# A parent project that adds this folder must compile its own files that include ocpgen's headers
# for the same instruction set.
include_guard(GLOBAL)
include(CheckCXXSourceCompiles)

set(OCPGEN_ISA generic CACHE STRING "Instruction set of every target: native, avx512, avx2, sse2 or generic")
set_property(CACHE OCPGEN_ISA PROPERTY STRINGS native avx512 avx2 sse2 generic)

set(ocpgen_isa_flags_native -march=native)
set(ocpgen_isa_flags_avx512 -march=x86-64-v4)
set(ocpgen_isa_flags_avx2 -march=x86-64-v3)
set(ocpgen_isa_flags_sse2 -march=x86-64)
set(ocpgen_isa_flags_generic "")
if(NOT OCPGEN_ISA MATCHES "^(native|avx512|avx2|sse2|generic)$")
  message(FATAL_ERROR "OCPGEN_ISA must be native, avx512, avx2, sse2 or generic, not '${OCPGEN_ISA}'")
endif()
set(OCPGEN_ISA_FLAGS ${ocpgen_isa_flags_${OCPGEN_ISA}})
add_compile_options(${OCPGEN_ISA_FLAGS})

# GCC 12.0-12.2 reports the self-initialised `__Y = __Y` of its own _mm512_undefined_pd()
# (avx512fintrin.h) as uninitialized once Eigen's AVX-512 reductions are inlined: a false positive
# inside the compiler's header, fixed in 12.3. Silenced only where AVX-512 is on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3 AND OCPGEN_ISA_FLAGS)
  set(CMAKE_REQUIRED_FLAGS ${OCPGEN_ISA_FLAGS})
  check_cxx_source_compiles("#ifndef __AVX512F__\n#error no AVX-512\n#endif\nint main() { return 0; }" OCPGEN_ISA_HAS_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  if(OCPGEN_ISA_HAS_AVX512)
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-uninitialized> $<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
  endif()
endif()
message(STATUS "ocpgen: instruction set ${OCPGEN_ISA} (${OCPGEN_ISA_FLAGS})")
