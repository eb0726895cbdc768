# Host programs built on the generated solvers (may allocate and throw).
add_subdirectory(flight)
add_subdirectory(rti_vs_nmpc)
