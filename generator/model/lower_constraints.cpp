// Constraints and bounds: relations normalised to lower <= h <= upper rows, back-offs, slack
// weights and run-time switches.
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "model/lowering.hpp"

namespace ocpgen::model {

using expr::Expr;
using expr::Matrix;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// An option's value for row k: a scalar option applies to every row.
Expr option_entry(const Value& v, std::size_t k) { return v.m[v.is_scalar() ? 0 : static_cast<int>(k)]; }

}  // namespace

std::vector<Lowering::Row> Lowering::relation_rows(const Node& relation, int order, const std::string& what,
                                                   Matrix& shape) {
  if (relation.kind != Node::Kind::relation) {
    diagnostics_.error(relation.where, fmt::format("expected a relation (<=, >= or ==) in {}", what));
    return {};
  }
  const std::vector<std::string>& ops = relation.ops;
  for (const std::string& op : ops) {
    if (op == "<" || op == ">") {
      diagnostics_.error(relation.where, fmt::format("strict inequality '{}' in {}: use '{}='", op, what, op));
      return {};
    }
  }
  bool upward = std::all_of(ops.begin(), ops.end(), [](const std::string& o) { return o == "<="; });
  bool downward = std::all_of(ops.begin(), ops.end(), [](const std::string& o) { return o == ">="; });
  bool equal = ops.size() == 1 && ops[0] == "==";
  if (!upward && !downward && !equal) {
    diagnostics_.error(relation.where, fmt::format("{} mixes directions: write lo <= e <= hi", what));
    return {};
  }
  std::vector<Value> values;
  for (const Node& a : relation.args) values.push_back(eval(a, order));
  for (const Value& v : values)
    if (!v.ok) return {};
  if (downward) std::reverse(values.begin(), values.end());
  auto is_bound = [&](const Value& v) { return !dependence_->of(v.m.entries()).x && !dependence_->of(v.m.entries()).u; };
  const Value inf = Value::scalar(infinity), minus_inf = Value::scalar(-infinity);
  Value lower, h, upper;
  if (values.size() == 3) {
    lower = values[0], h = values[1], upper = values[2];
    if (!parameters_only(lower, relation.args.front().where, fmt::format("the lower side of {}", what)) ||
        !parameters_only(upper, relation.args.back().where, fmt::format("the upper side of {}", what)))
      return {};
  } else if (is_bound(values[1])) {
    lower = equal ? values[1] : minus_inf, h = values[0], upper = values[1];
  } else if (is_bound(values[0])) {
    lower = values[0], h = values[1], upper = equal ? values[0] : inf;
  } else {
    h = ops_.binary("-", values[0], values[1], relation.where);
    if (!h.ok) return {};
    lower = equal ? Value::scalar(0.0) : minus_inf, upper = Value::scalar(0.0);
  }
  for (const Value* side : {&lower, &upper}) {
    if (!side->is_scalar() && (side->m.rows() != h.m.rows() || side->m.cols() != h.m.cols())) {
      diagnostics_.error(relation.where, fmt::format("dimension mismatch in {}: {} and {}", what, h.shape(), side->shape()));
      return {};
    }
  }
  if (!dependence_->of(h.m.entries()).x && !dependence_->of(h.m.entries()).u) {
    diagnostics_.error(relation.where, fmt::format("{} depends on neither states nor controls", what));
    return {};
  }
  shape = h.m;
  std::vector<Row> rows;
  for (int k = 0; k < h.m.size(); ++k)
    rows.push_back({lower.m[lower.is_scalar() ? 0 : k], h.m[k], upper.m[upper.is_scalar() ? 0 : k]});
  return rows;
}

void Lowering::lower_constraint(const Statement& s, int order, const std::string& suffix) {
  const std::string name = s.name + suffix;
  const std::string what = fmt::format("constraint '{}'", name);
  Matrix shape;
  std::vector<Row> rows = relation_rows(*s.value, order, what, shape);
  if (rows.empty()) return;
  const std::optional<ConstraintOptions> options = constraint_options(s, rows.size(), what, order);
  if (!options) return;
  if (!constraint_kind_valid(s, rows, name, what)) return;
  reserve_rows(rows.size(), s.where);
  ocp::ConstraintRows& out = s.terminal ? problem_.terminal_constraints : problem_.stage_constraints;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    Row r = rows[k];
    if (s.backoff && !back_off(s, options->backoff, k, what, r)) return;
    if (s.when) {
      r.lower = expr::select(option_entry(options->when, k), r.lower, -infinity);
      r.upper = expr::select(option_entry(options->when, k), r.upper, infinity);
    }
    append_constraint_row(s, *options, k, r, out);
    out.row_names.push_back(row_name(name, shape, static_cast<int>(k)));
    out.row_statements.push_back(s.name);
  }
}

// An option is a scalar or one value per row, and depends on parameters only.
std::optional<Value> Lowering::constraint_option(const std::optional<Node>& node, const char* label, double fallback,
                                                 std::size_t rows, const std::string& what, int order) {
  if (!node) return Value::scalar(fallback);
  Value v = eval(*node, order);
  if (!v.ok) return std::nullopt;
  if (!v.is_scalar() && v.m.size() != static_cast<int>(rows)) {
    diagnostics_.error(node->where, fmt::format("dimension mismatch in the {} of {}: {} rows and {}", label, what,
                                                rows, v.shape()));
    return std::nullopt;
  }
  if (!parameters_only(v, node->where, fmt::format("the {} of {}", label, what))) return std::nullopt;
  return v;
}

// All four options are evaluated before any failure stops the constraint, so each reports its errors.
std::optional<Lowering::ConstraintOptions> Lowering::constraint_options(const Statement& s, std::size_t rows,
                                                                        const std::string& what, int order) {
  auto backoff = constraint_option(s.backoff, "back-off", 0.0, rows, what, order);
  auto l1 = constraint_option(s.l1, "l1 weight", 0.0, rows, what, order);
  auto l2 = constraint_option(s.l2, "l2 weight", 0.0, rows, what, order);
  auto when = constraint_option(s.when, "condition", 1.0, rows, what, order);
  if (!backoff || !l1 || !l2 || !when) return std::nullopt;
  return ConstraintOptions{*backoff, *l1, *l2, *when};
}

// Slack weights go with soft constraints only, and a terminal constraint cannot depend on controls.
bool Lowering::constraint_kind_valid(const Statement& s, const std::vector<Row>& rows, const std::string& name,
                                     const std::string& what) {
  if (s.soft && !s.l1 && !s.l2) {
    diagnostics_.error(s.where, fmt::format("soft {} needs a slack weight (l1 or l2)", what));
    return false;
  }
  if (!s.soft && (s.l1 || s.l2)) {
    diagnostics_.error(s.l1 ? s.l1->where : s.l2->where, fmt::format("slack weights need a soft constraint: 'soft constraint {}'", name));
    return false;
  }
  if (s.terminal) {
    for (const Row& r : rows) {
      if (dependence_->of(r.h).u) {
        diagnostics_.error(s.value->where, fmt::format("terminal {} depends on controls", what));
        return false;
      }
    }
  }
  return true;
}

// The normalised, backed-off form of the spec: h / ((1 - eps) hmax) <= 1, h / ((1 + eps) hmin) >= 1.
bool Lowering::back_off(const Statement& s, const Value& backoff, std::size_t k, const std::string& what, Row& r) {
  bool has_lower = !r.lower.is_constant(-infinity), has_upper = !r.upper.is_constant(infinity);
  if (has_lower == has_upper) {
    diagnostics_.error(s.backoff->where, fmt::format("a back-off needs a one-sided constraint ({})", what));
    return false;
  }
  Expr limit = has_upper ? r.upper : r.lower;
  if (limit.is_constant() && limit.constant_value() <= 0) {
    diagnostics_.error(s.backoff->where, fmt::format("a back-off needs a positive limit, {} has {}", what,
                                                     limit.constant_value()));
    return false;
  }
  Expr eps = option_entry(backoff, k);
  r.h = r.h / ((has_upper ? 1.0 - eps : 1.0 + eps) * limit);
  (has_upper ? r.upper : r.lower) = 1.0;
  return true;
}

// Row k's expressions, moved into the problem's graph, with its slack weights if soft.
void Lowering::append_constraint_row(const Statement& s, const ConstraintOptions& options, std::size_t k,
                                     const Row& r, ocp::ConstraintRows& out) {
  auto& graph = *problem_.graph;
  out.h.push_back(graph.adopt(r.h));
  out.lower.push_back(graph.adopt(r.lower));
  out.upper.push_back(graph.adopt(r.upper));
  out.soft.push_back(s.soft);
  if (s.soft) {
    out.z_lower.push_back(graph.adopt(option_entry(options.l1, k)));
    out.z_upper.push_back(graph.adopt(option_entry(options.l1, k)));
    out.Z_lower.push_back(graph.adopt(option_entry(options.l2, k)));
    out.Z_upper.push_back(graph.adopt(option_entry(options.l2, k)));
  }
}

void Lowering::lower_bound(const Statement& s, int order) {
  Matrix shape;
  std::vector<Row> rows = relation_rows(*s.value, order, "a bound", shape);
  // Which variable is each row's middle? Only single state or control entries qualify.
  std::map<int, std::pair<bool, int>> variable_of;  // node id -> (is state, index)
  for (std::size_t i = 0; i < problem_.x.size(); ++i) variable_of[problem_.x[i].id()] = {true, static_cast<int>(i)};
  for (std::size_t i = 0; i < problem_.u.size(); ++i) variable_of[problem_.u[i].id()] = {false, static_cast<int>(i)};
  for (const Row& r : rows) {
    auto found = r.h.is_literal() ? variable_of.end() : variable_of.find(r.h.id());
    if (found == variable_of.end()) {
      diagnostics_.error(s.value->where, "a bound applies to states or controls (or their entries); use 'constraint' "
                                         "for an expression");
      return;
    }
    auto [is_state, index] = found->second;
    std::vector<ocp::Bound>& bounds = is_state ? problem_.state_bounds : problem_.control_bounds;
    std::map<int, std::size_t>& position = is_state ? state_bound_of_ : control_bound_of_;
    auto existing = position.find(index);
    if (existing == position.end()) {
      position[index] = bounds.size();
      bounds.push_back({index, problem_.graph->adopt(r.lower), problem_.graph->adopt(r.upper)});
      continue;
    }
    // A second bound may supply the side the first left open (bound u >= 0, then bound u <= 1).
    ocp::Bound& b = bounds[existing->second];
    bool lower_given = !r.lower.is_constant(-infinity), upper_given = !r.upper.is_constant(infinity);
    if ((lower_given && !b.lower.is_constant(-infinity)) || (upper_given && !b.upper.is_constant(infinity))) {
      const std::string& variable = problem_.graph->variable_name(static_cast<int>(problem_.graph->node(r.h.id()).value));
      diagnostics_.error(s.value->where, fmt::format("duplicate bound on {}", variable));
      return;
    }
    if (lower_given) b.lower = problem_.graph->adopt(r.lower);
    if (upper_given) b.upper = problem_.graph->adopt(r.upper);
  }
}

}  // namespace ocpgen::model
