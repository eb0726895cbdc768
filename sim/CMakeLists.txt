# The closed-loop flight simulator of the generated aircraft solver: one library per folder, each
# over the ones it names. It sees the solver only through the generated public headers
# (aircraft_solver.hpp: sizes, StateIndex, the named parameters); the programs in apps/ link the
# solver library they fly (tests/sim and tests/generated test the parts).
#   plant     the aircraft's physics (Odeint), its envelope and trim
#   scenario  scenario files, the reference path, event schedules
#   control   the Controller interface, the runtime data, the RTI adapter and its aircraft policy
#   nmpc      the generated solver as a Controller (the simulator's one heavy unit)
#   converged Ipopt solved to convergence at every step, as a Controller (host only)
#   run       the closed loop
#   report    summaries, time series, run.json
#   escape    the plant's best escape from a ball (Ipopt)
#   campaign  Monte Carlo draws, measurement noise, one campaign shard
# scenarios/ holds the scenario files (docs/scenarios.md).

# The generated aircraft solver's headers without its library: whoever links a simulator part
# chooses the solver's profile (host or firmware) beside it.
add_library(sim_aircraft_api INTERFACE)
target_include_directories(sim_aircraft_api INTERFACE ${OCPGEN_GENERATED_DIR}/aircraft)
target_link_libraries(sim_aircraft_api INTERFACE ocpgen::runtime)

foreach(part plant scenario control nmpc converged run report escape campaign)
  add_subdirectory(${part})
endforeach()
