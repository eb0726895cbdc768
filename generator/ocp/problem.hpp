#pragma once
// The checked optimal control problem: what the model front end produces and every emitter reads.
// Expressions are nodes of one expression graph (generator/expr/graph.hpp); sizes follow
// runtime/include/ocpgen/model.hpp, whose conventions (cost 1/2 sum w r^2, soft rows, bounds
// depending on parameters only) this structure mirrors one to one.
#include <memory>
#include <string>
#include <vector>

#include "expr/graph.hpp"

namespace ocpgen::ocp {

struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// A named state, control or parameter block; matrices are stored column-major.
struct Symbol {
  std::string name;
  int rows = 1;
  int cols = 1;
  int offset = 0;          // first index in x, u or p
  std::string comment;     // the model file's comment (units), for the generated API's docs
  SourceLocation where;
  int size() const { return rows * cols; }
};

struct Parameter : Symbol {
  std::vector<double> default_value;  // size(), column-major
};

// Least-squares cost 1/2 sum_i w_i r_i^2; weights depend on parameters only.
struct LeastSquares {
  std::vector<expr::Expr> residual;
  std::vector<expr::Expr> weight;
  std::vector<std::string> row_names;  // e.g. "x_ref[3]", for the generated docs and check output
};

// lower <= h <= upper; lower, upper and the slack weights depend on parameters only.
// Rows with soft[i] get slacks penalised by 1/2 Z s^2 + z s on each side.
struct ConstraintRows {
  std::vector<expr::Expr> h;
  std::vector<expr::Expr> lower, upper;
  std::vector<bool> soft;
  std::vector<expr::Expr> z_lower, z_upper, Z_lower, Z_upper;  // one per soft row, in row order
  std::vector<std::string> row_names;
  // The constraint statement each row comes from (its name without a loop's or a vector's index):
  // the generated SoftRowIndex names each statement's soft rows.
  std::vector<std::string> row_statements;
};

// lower <= v[index] <= upper for one state or control component.
struct Bound {
  int index = 0;
  expr::Expr lower, upper;
};

enum class Integrator { explicit_rk4, radau_iia, gauss_legendre };

// The one floating-point type of the generated code and of the runtime it instantiates
// (`ocpgen generate --precision`); the generator itself computes in double.
enum class Precision { double_, float_ };

struct Discretization {
  int N = 20;
  double horizon = 10.0;
  Integrator integrator = Integrator::radau_iia;
  int stages = 2;             // collocation stages (4 for RK4)
  int steps = 4;              // integrator steps per shooting interval
  int newton_iterations = 2;  // collocation only
  double dt() const { return horizon / N; }
};

struct Problem {
  std::string name;                    // C++ namespace of the generated code
  std::shared_ptr<expr::Graph> graph;  // owns every node below
  std::vector<Symbol> states, controls;
  std::vector<Parameter> parameters;
  std::vector<expr::Expr> x, u, p;     // the variable nodes, flattened in offset order
  std::vector<expr::Expr> ode;         // dx/dt, nx entries
  LeastSquares stage_cost, terminal_cost;  // terminal residuals depend on x and p only
  ConstraintRows stage_constraints, terminal_constraints;
  std::vector<Bound> state_bounds, control_bounds;
  Discretization discretization;
  Precision precision = Precision::double_;
  // Named intermediate expressions (the model's lets), for `ocpgen eval --print` and debugging.
  std::vector<std::pair<std::string, std::vector<expr::Expr>>> named;
};

}  // namespace ocpgen::ocp
