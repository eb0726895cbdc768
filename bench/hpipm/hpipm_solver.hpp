#pragma once
// HPIPM's OCP-QP interior-point solver on a Problem (hpipm_problem.hpp), optionally after HPIPM's
// own partial condensing to fewer stages. Its memory is allocated once, at construction.
#include <memory>
#include <vector>

#include "hpipm_problem.hpp"

namespace ocpgen::bench::hpipm {

enum class Mode { speed_abs, speed, balance, robust };

class Solver {
 public:
  // condensed_stages: 0 (or N) solves the QP as it is, else HPIPM condenses it to that many stages.
  Solver(const Problem& problem, int condensed_stages, Mode mode, double tolerance);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  int solve();  // HPIPM's status (0 = success)
  int iterations() const;
  std::vector<double> u0() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ocpgen::bench::hpipm
