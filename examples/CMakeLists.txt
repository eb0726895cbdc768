# Host programs built on the generated solvers (may allocate and throw).
add_subdirectory(flight)
