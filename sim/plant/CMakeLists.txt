# The simulated aircraft: the spec's dynamics integrated by Boost.Odeint, the flight envelope and
# wings-level trim, written independently of the generated model (only the state layout is shared).
ocpgen_find_boost()
add_library(sim_plant STATIC aerodynamics.cpp aircraft_plant.cpp envelope.cpp trim.cpp)
target_include_directories(sim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_plant PUBLIC sim_aircraft_api Eigen3::Eigen Boost::boost)
ocpgen_warnings(sim_plant)
