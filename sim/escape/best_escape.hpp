#pragma once
// The best escape the plant can fly from a ball: an optimal control problem on the plant's own
// model (aircraft_plant.hpp), maximising the closest approach to the ball's centre over a window
// after the reveal, with the actuators' rate and deflection limits and the thrust range. Max-min
// as an epigraph: maximise s subject to |p(t_k) - c|^2 / R^2 >= s at every sample t_k. Direct
// multiple shooting (one shooting interval per sample, the control held over it, fixed-step RK4
// inside), solved by Ipopt with a limited-memory Hessian from several initial manoeuvres; the
// best optimum is flown again by the plant's adaptive integrator as a check of the NLP's
// integrator. Host only: allocates, throws, seconds per solve.
#include <string>
#include <vector>

#include "aircraft_plant.hpp"

namespace flight {

struct EscapeProblem {
  State x0{};             // the plant state at the reveal
  Vec3 centre{};          // the ball
  double radius = 1.0;
  double window = 4.0;    // s after the reveal
  double sample = 0.05;   // s, one shooting interval per sample
  int rk4_steps = 5;      // per interval: h = 0.01 s keeps RK4 stable on the fast pitch mode
  Vec3 du_max{airframe::du_max, airframe::du_max, airframe::du_max};  // deg/s
  WindField wind{};       // the plant's air
  double t0 = 0.0;        // s, the reveal time (the wind field's clock)
  PlantModel model{};     // the plant's coefficients
};

// A starting manoeuvre: surface rates (deg/s) and thrust setpoint held from the reveal, the
// rates stopping at the deflection limits.
struct Manoeuvre {
  std::string name;
  Control u;
};

// The 27 bang-bang manoeuvres: each surface rate at -du_max, 0 or +du_max, full thrust.
std::vector<Manoeuvre> held_rate_manoeuvres();

struct EscapeSolve {
  std::string start;
  double start_ratio = 0.0;  // the starting manoeuvre's own min |p - c| / R
  std::string status;  // Ipopt's return status by name
  int iterations = 0;
  double ratio = 0.0;  // sqrt(s) at the solve's end: min |p - c| / R over the samples
};

struct EscapeResult {
  double ratio = 0.0;           // the best optimum over the starts, min |p - c| / R
  double replayed_ratio = 0.0;  // the same controls flown by the plant (adaptive integrator)
  double best_start_ratio = 0.0;  // the best of the manoeuvres themselves (the NLP's integrator)
  std::vector<Control> controls;  // the best optimum's, one per sample interval
  std::vector<EscapeSolve> solves;
  double seconds = 0.0;  // wall time of all solves
};

// Ipopt starts from the `starts` best of the manoeuvres (ranked by their own closest approach).
// Throws std::runtime_error if no start gives a finite optimum.
EscapeResult best_escape(const EscapeProblem& problem,
                         const std::vector<Manoeuvre>& manoeuvres = held_rate_manoeuvres(),
                         int starts = 3);

// min over the samples of |p - c| / R when the plant (adaptive integrator) flies `controls`,
// one per sample interval, from the problem's x0.
double flown_ratio(const EscapeProblem& problem, const std::vector<Control>& controls);

}  // namespace flight
