#pragma once
// The scalar expression graph: a DAG of hash-consed nodes owned by one `Graph`, handled through the
// small value type `Expr` (graph pointer + node id).
//
// - Hash-consing: the same operation on the same operands is one node; operands of commutative
//   operations (+, *, min, max, eq) are ordered by node id first, so a*b and b*a are one node.
// - Every node is built through `Graph::make`, which folds constants and applies local rewrites
//   (x*0 = 0, x*1 = x, x+0 = x, x-x = 0, --x = x, x/1 = x, x*select(c,1,0) = select(c,x,0), ...).
//   x*0 = 0 is a *structural* rewrite, as in every AD tool: it holds for finite x only.
// - Every operation has one entry in the op table (op_table.hpp): value, partial derivatives as
//   graph expressions, C++ spelling. Evaluator, AD and emitter all read that table.
// - NaN traps: select(c, a, b) evaluates as a ternary (never c*a + (1-c)*b), and the derivative
//   of select is select(c, da, 0), so a NaN or inf in the inactive branch never leaks; min, max,
//   abs and sat differentiate through selects too. d sqrt(x) at x = 0 is +inf by design (the true
//   one-sided value); write sqrt(x + eps) or guard with select where 0 is reachable.
// - An `Expr` built from a double without a graph (`Expr e = 2.0;`) is a *literal*: it joins the
//   graph of the first graph expression it is combined with. A default-constructed Expr is 0.
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace ocpgen::expr {

class Graph;

// Operations, in op-table order (op_table.hpp). Arity 0: constant, variable.
enum class Op : std::uint8_t {
  constant, variable,
  add, sub, mul, div, neg,
  pow,  // real exponent: x^y = exp(y log x); integer constant exponents are expanded by pow()
  sqrt, exp, log, sin, cos, tan, atan, atan2, tanh, abs,
  min, max,
  lt, le, eq,  // 1.0 if the relation holds, else 0.0 (gt, ge are lt, le with swapped operands)
  select,      // select(c, a, b) = c != 0 ? a : b
  count_       // number of operations (not an operation)
};

// A handle to one node of a graph (or a graph-less literal). Cheap to copy; compares by identity.
class Expr {
 public:
  Expr() = default;                         // the literal 0
  Expr(double literal) : literal_(literal) {}  // NOLINT: implicit, so expressions mix with numbers
  Expr(Graph* graph, int id) : graph_(graph), id_(id) {}

  Graph* graph() const { return graph_; }
  int id() const { return id_; }            // -1 for a literal
  bool is_literal() const { return graph_ == nullptr; }

  Op op() const;                            // Op::constant for a literal
  bool is_constant() const { return op() == Op::constant; }
  bool is_constant(double v) const { return is_constant() && constant_value() == v; }
  double constant_value() const;            // requires is_constant()
  bool is_variable() const { return op() == Op::variable; }
  Expr operand(int i) const;                // i < arity(op())

  // Identity (same graph node, or equal literals), not numeric equality: see eq() for that.
  friend bool same(const Expr& a, const Expr& b) {
    return a.graph_ == b.graph_ && a.id_ == b.id_ && (a.graph_ != nullptr || a.literal_ == b.literal_);
  }

 private:
  Graph* graph_ = nullptr;
  int id_ = -1;
  double literal_ = 0.0;
};

struct Node {
  Op op = Op::constant;
  int args[3] = {-1, -1, -1};
  double value = 0.0;  // the constant's value, or the variable's index among the graph's variables
};

// A graph or matrix would grow past its limit (a model that unrolls to millions of nodes).
struct LimitExceeded : std::length_error {
  using std::length_error::length_error;
};

class Graph {
 public:
  Graph() = default;
  Graph(const Graph&) = delete;             // Expr handles point into the graph
  Graph& operator=(const Graph&) = delete;

  // A new input symbol (each call is a new variable, even for an equal name).
  Expr variable(std::string name);
  Expr constant(double value);
  // The simplifying, hash-consing constructor of every node. Operands may be literals or nodes of
  // this graph. Throws std::invalid_argument on a wrong arity or an operand of another graph.
  Expr make(Op op, Expr a = Expr(), Expr b = Expr(), Expr c = Expr());
  // A literal moved into this graph (graph expressions are returned unchanged).
  Expr adopt(Expr e);

  int size() const { return static_cast<int>(nodes_.size()); }
  // At most `nodes` nodes from now on: building one more throws LimitExceeded (the graph is unchanged).
  void set_node_limit(int nodes) { node_limit_ = nodes; }
  const Node& node(int id) const { return nodes_.at(static_cast<std::size_t>(id)); }
  Expr expr(int id) { return Expr(this, id); }

  int variable_count() const { return static_cast<int>(variables_.size()); }
  Expr variable_at(int index) { return Expr(this, variables_.at(static_cast<std::size_t>(index))); }
  const std::string& variable_name(int index) const { return variable_names_.at(static_cast<std::size_t>(index)); }

  // A readable name for a node (a model symbol or let), used by the emitter for temporaries.
  // The first name given to a node wins; names are sanitised into C++ identifiers on emission.
  void set_name(Expr e, std::string name);
  const std::string* name_of(int id) const;

 private:
  struct Key {
    Op op;
    int a, b, c;
    std::uint64_t bits;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept;
  };
  Expr intern(const Node& node);
  Expr simplify(Op op, Expr a, Expr b, Expr c);
  std::optional<Expr> rewrite_arithmetic(Op op, Expr a, Expr b);
  std::optional<Expr> rewrite_flag_product(Expr a, Expr b);
  std::optional<Expr> rewrite_other(Op op, Expr a, Expr b, Expr c);
  Expr intern_operands(Op op, Expr a, Expr b, Expr c);

  void check_room() const;

  std::vector<Node> nodes_;
  int node_limit_ = std::numeric_limits<int>::max();
  std::unordered_map<Key, int, KeyHash> index_;
  std::vector<int> variables_;
  std::vector<std::string> variable_names_;
  std::unordered_map<int, std::string> names_;
};

// Arithmetic (numbers mix in through Expr's implicit literal constructor).
Expr operator+(const Expr& a, const Expr& b);
Expr operator-(const Expr& a, const Expr& b);
Expr operator*(const Expr& a, const Expr& b);
Expr operator/(const Expr& a, const Expr& b);
Expr operator-(const Expr& a);
Expr& operator+=(Expr& a, const Expr& b);
Expr& operator-=(Expr& a, const Expr& b);
Expr& operator*=(Expr& a, const Expr& b);
Expr& operator/=(Expr& a, const Expr& b);

// pow(x, n) for an integer n is expanded exactly into products (square-and-multiply; 1/x^|n| for
// n < 0). pow(x, y) with a constant integral y takes the same path; otherwise it is Op::pow,
// defined for x > 0 (and x = 0 with y > 0).
Expr pow(const Expr& x, int n);
Expr pow(const Expr& x, double y);  // so pow(x, 2.5) never converts 2.5 to int
Expr pow(const Expr& x, const Expr& y);
Expr sqrt(const Expr& x);
Expr exp(const Expr& x);
Expr log(const Expr& x);
Expr sin(const Expr& x);
Expr cos(const Expr& x);
Expr tan(const Expr& x);
Expr atan(const Expr& x);
Expr atan2(const Expr& y, const Expr& x);
Expr tanh(const Expr& x);
Expr abs(const Expr& x);
Expr min(const Expr& a, const Expr& b);
Expr max(const Expr& a, const Expr& b);
Expr square(const Expr& x);  // x*x
// Hard saturation: min(max(x, lo), hi) (lo <= hi).
Expr sat(const Expr& x, const Expr& lo, const Expr& hi);
// Smooth saturation onto (lo, hi): lo + (hi - lo) (1 + tanh(2 (x - mid) / (hi - lo))) / 2 with
// mid = (lo + hi) / 2; slope 1 at mid, like sat, and C-infinity everywhere.
Expr smooth_sat(const Expr& x, const Expr& lo, const Expr& hi);

// Comparisons give 1.0 or 0.0 and have zero derivative.
Expr lt(const Expr& a, const Expr& b);
Expr le(const Expr& a, const Expr& b);
Expr gt(const Expr& a, const Expr& b);
Expr ge(const Expr& a, const Expr& b);
Expr eq(const Expr& a, const Expr& b);
// cond != 0 ? a : b; only the chosen branch reaches the value and the derivatives.
Expr select(const Expr& cond, const Expr& a, const Expr& b);

}  // namespace ocpgen::expr
