#pragma once
// A user clock for the solvers' timing and time budgets.

namespace ocpgen {

// Seconds since any epoch; only differences are used.
using ClockFunction = double (*)() noexcept;

}  // namespace ocpgen
