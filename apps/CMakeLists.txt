# The simulator's programs, each in its folder (build/apps/<program>/<program>): flight_sim (the
# scenarios and the campaigns) and rti_vs_nmpc (RTI against Ipopt at every step). Host programs:
# they may allocate and throw.
ocpgen_find_cli11()
ocpgen_find_fmt()
add_subdirectory(command_line)
add_subdirectory(flight_sim)
add_subdirectory(rti_vs_nmpc)
