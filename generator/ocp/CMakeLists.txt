# The checked optimal control problem every emitter reads, what its expressions depend on, and
# its summary (`ocpgen check`).
add_library(ocpgen_ocp STATIC dependence.cpp summary.cpp)
target_link_libraries(ocpgen_ocp PUBLIC ocpgen_ad)
ocpgen_warnings(ocpgen_ocp)
