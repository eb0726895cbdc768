#pragma once
// Name resolution, shape checking and lowering of a parsed model into an ocp::Problem, in one pass
// over the statements (internal to the front end; the entry point is model/load.hpp).
//
// Order rules (docs/language.md): constants, parameters, states and controls must be declared
// before they are used; `let` definitions may be used anywhere (they are resolved on demand, and a
// cycle among them is an error). Loop bodies are unrolled; their lets are local to one iteration.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/ast.hpp"
#include "model/limits.hpp"
#include "model/values.hpp"
#include "ocp/dependence.hpp"
#include "ocp/problem.hpp"

namespace ocpgen::model {

class Lowering {
 public:
  Lowering(const Program& program, Diagnostics& diagnostics, std::string name, SourceLocation model_start);
  std::optional<ocp::Problem> run();

 private:
  struct Declaration {
    enum class State { pending, active, done };
    const Statement* statement = nullptr;
    int order = 0;  // index of the top-level statement
    State state = State::pending;
    Value value;
    int symbol = -1;  // index into states, controls or parameters
  };
  struct Row {
    expr::Expr lower, h, upper;
  };

  struct ConstraintOptions {
    Value backoff, l1, l2, when;  // each a scalar or one value per row
  };

  struct LimitReached {};  // thrown after a limit's error is reported: lowering stops there

  // declarations and passes (lower_statements.cpp)
  void lower_all();
  void reserve_rows(std::size_t count, const SourceLocation& where);  // throws LimitReached past max_rows
  void declare(const Statement& s, int order);
  void check_derived_parameter_names();
  // The declaration `s` made, or nullptr (a duplicate or a built-in name, reported by declare).
  Declaration* declaration_of(const Statement& s);
  void create_variables();
  void discretize(const Statement& s, int order);
  void lower(const Statement& s, int order, const std::string& suffix);
  void lower_parameter_default(const Statement& s, int order);
  void lower_der(const Statement& s, int order);
  void lower_cost(const Statement& s, int order, const std::string& suffix);
  void lower_constraint(const Statement& s, int order, const std::string& suffix);
  void lower_bound(const Statement& s, int order);
  void lower_loop(const Statement& s, int order, const std::string& suffix);
  void finish();
  std::vector<Row> relation_rows(const Node& relation, int order, const std::string& what, expr::Matrix& shape);
  // constraint pieces (lower_constraints.cpp)
  std::optional<Value> constraint_option(const std::optional<Node>& node, const char* label, double fallback,
                                         std::size_t rows, const std::string& what, int order);
  std::optional<ConstraintOptions> constraint_options(const Statement& s, std::size_t rows, const std::string& what,
                                                      int order);
  bool constraint_kind_valid(const Statement& s, const std::vector<Row>& rows, const std::string& name,
                             const std::string& what);
  bool back_off(const Statement& s, const Value& backoff, std::size_t k, const std::string& what, Row& r);
  void append_constraint_row(const Statement& s, const ConstraintOptions& options, std::size_t k, const Row& r,
                             ocp::ConstraintRows& out);

  // expressions (lower.cpp)
  Value eval(const Node& n, int order);
  Value resolve(const Node& n, int order);
  Value index(const Node& n, int order);
  Value force(Declaration& d, const SourceLocation& use);
  std::optional<int> constant_integer(const Node& n, int order, const char* what, int min, int max);
  bool parameters_only(const Value& v, const SourceLocation& where, const std::string& what);
  std::vector<std::string> visible_names() const;

  const Program& program_;
  Diagnostics& diagnostics_;
  SourceLocation model_start_;
  ocp::Problem problem_;
  Operations ops_;
  std::map<std::string, Declaration> globals_;
  std::vector<std::map<std::string, Value>> locals_;  // loop scopes, innermost last
  std::vector<std::string> let_stack_;                // lets being resolved, for cycle reports
  std::optional<ocp::DependenceAnalysis> dependence_;
  std::optional<double> dt_;
  std::vector<std::vector<expr::Expr>> ode_;          // per state symbol
  std::vector<const Statement*> der_of_;              // per state symbol: its `der` statement
  std::map<int, std::size_t> state_bound_of_, control_bound_of_;  // component index -> position in the bound list
  SourceLocation current_;  // the statement being lowered, for errors about limits
  long unrolled_ = 0;       // loop bodies unrolled so far
  std::size_t rows_ = 0;    // cost and constraint rows and bounds so far
};

std::string row_name(const std::string& base, const expr::Matrix& shape, int k);

}  // namespace ocpgen::model
