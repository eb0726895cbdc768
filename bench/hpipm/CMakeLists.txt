# hpipm_compare (bench/hpipm/main.cpp): ocpgen's QP solver against HPIPM on the same QPs. HPIPM is
# not a dependency of this project and no Debian package carries it: build HPIPM and BLASFEO
# yourself (docs/hpipm.md) and point OCPGEN_HPIPM_PREFIX at their install prefix.
# Compare builds for one instruction set: this build's OCPGEN_ISA and BLASFEO's TARGET.
set(OCPGEN_HPIPM_PREFIX "" CACHE PATH "Install prefix of HPIPM and BLASFEO, to build bench/hpipm (off if empty)")
if(NOT OCPGEN_HPIPM_PREFIX)
  return()
endif()
find_library(OCPGEN_HPIPM_LIBRARY hpipm PATHS ${OCPGEN_HPIPM_PREFIX}/lib NO_DEFAULT_PATH REQUIRED)
find_library(OCPGEN_BLASFEO_LIBRARY blasfeo PATHS ${OCPGEN_HPIPM_PREFIX}/lib NO_DEFAULT_PATH REQUIRED)
add_executable(hpipm_compare main.cpp hpipm_solver.cpp)
target_include_directories(hpipm_compare PRIVATE ${PROJECT_SOURCE_DIR}/tests/qp ${PROJECT_SOURCE_DIR}/bench/qp)
target_include_directories(hpipm_compare SYSTEM PRIVATE ${OCPGEN_HPIPM_PREFIX}/include)
target_compile_definitions(hpipm_compare PRIVATE OCPGEN_QP_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/qp/data")
target_link_libraries(hpipm_compare PRIVATE ocpgen::runtime benchmark::benchmark ${OCPGEN_HPIPM_LIBRARY}
                                            ${OCPGEN_BLASFEO_LIBRARY} m)
ocpgen_warnings(hpipm_compare)
