#pragma once
// The generated aircraft NMPC (generated/aircraft, from models/aircraft.ocp) as a simulator
// Controller. Declared here, defined in its own translation unit: the generated model is the one
// large file of the build, and only that unit includes it.
#include <memory>

#include "controller.hpp"
#include "rti_controller.hpp"

namespace flight {

std::unique_ptr<Controller> make_nmpc_controller(const RtiControllerOptions& options = {});

}  // namespace flight
