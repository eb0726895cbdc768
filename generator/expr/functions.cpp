// The free functions and operators of graph.hpp: each finds the operands' graph and calls
// Graph::make; an operation on literals only is folded to a literal through the op table.
#include <cmath>
#include <stdexcept>

#include "expr/graph.hpp"
#include "expr/op_table.hpp"

namespace ocpgen::expr {
namespace {

Expr apply(Op op, const Expr& a, const Expr& b = Expr(), const Expr& c = Expr()) {
  Graph* g = nullptr;
  for (const Expr* e : {&a, &b, &c}) {
    if (e->is_literal()) continue;
    if (g && e->graph() != g) throw std::invalid_argument("operands of different graphs");
    g = e->graph();
  }
  if (g) return g->make(op, a, b, c);
  return Expr(op_info(op).value(a.constant_value(), b.constant_value(), c.constant_value()));
}

}  // namespace

Expr operator+(const Expr& a, const Expr& b) { return apply(Op::add, a, b); }
Expr operator-(const Expr& a, const Expr& b) { return apply(Op::sub, a, b); }
Expr operator*(const Expr& a, const Expr& b) { return apply(Op::mul, a, b); }
Expr operator/(const Expr& a, const Expr& b) { return apply(Op::div, a, b); }
Expr operator-(const Expr& a) { return apply(Op::neg, a); }
Expr& operator+=(Expr& a, const Expr& b) { return a = a + b; }
Expr& operator-=(Expr& a, const Expr& b) { return a = a - b; }
Expr& operator*=(Expr& a, const Expr& b) { return a = a * b; }
Expr& operator/=(Expr& a, const Expr& b) { return a = a / b; }

Expr pow(const Expr& x, int n) {
  // Square-and-multiply: exact (no exp/log), ceil(log2 n) squarings.
  unsigned long long k = n < 0 ? 0ull - static_cast<unsigned long long>(static_cast<long long>(n))
                               : static_cast<unsigned long long>(n);
  Expr result(1.0), base = x;
  while (k > 0) {
    if (k & 1ull) result = result * base;
    k >>= 1;
    if (k > 0) base = base * base;
  }
  return n < 0 ? 1.0 / result : result;
}

Expr pow(const Expr& x, const Expr& y) {
  if (y.is_constant()) {
    const double e = y.constant_value();
    if (e == std::trunc(e) && std::fabs(e) <= 64.0) return pow(x, static_cast<int>(e));
    if (e == 0.5) return sqrt(x);
  }
  return apply(Op::pow, x, y);
}

Expr pow(const Expr& x, double y) { return pow(x, Expr(y)); }

Expr sqrt(const Expr& x) { return apply(Op::sqrt, x); }
Expr exp(const Expr& x) { return apply(Op::exp, x); }
Expr log(const Expr& x) { return apply(Op::log, x); }
Expr sin(const Expr& x) { return apply(Op::sin, x); }
Expr cos(const Expr& x) { return apply(Op::cos, x); }
Expr tan(const Expr& x) { return apply(Op::tan, x); }
Expr atan(const Expr& x) { return apply(Op::atan, x); }
Expr atan2(const Expr& y, const Expr& x) { return apply(Op::atan2, y, x); }
Expr tanh(const Expr& x) { return apply(Op::tanh, x); }
Expr abs(const Expr& x) { return apply(Op::abs, x); }
Expr min(const Expr& a, const Expr& b) { return apply(Op::min, a, b); }
Expr max(const Expr& a, const Expr& b) { return apply(Op::max, a, b); }
Expr square(const Expr& x) { return x * x; }

Expr sat(const Expr& x, const Expr& lo, const Expr& hi) { return min(max(x, lo), hi); }

Expr smooth_sat(const Expr& x, const Expr& lo, const Expr& hi) {
  const Expr width = hi - lo;
  const Expr mid = 0.5 * (lo + hi);
  return lo + 0.5 * width * (1.0 + tanh(2.0 * (x - mid) / width));
}

Expr lt(const Expr& a, const Expr& b) { return apply(Op::lt, a, b); }
Expr le(const Expr& a, const Expr& b) { return apply(Op::le, a, b); }
Expr gt(const Expr& a, const Expr& b) { return apply(Op::lt, b, a); }
Expr ge(const Expr& a, const Expr& b) { return apply(Op::le, b, a); }
Expr eq(const Expr& a, const Expr& b) { return apply(Op::eq, a, b); }
Expr select(const Expr& cond, const Expr& a, const Expr& b) { return apply(Op::select, cond, a, b); }

}  // namespace ocpgen::expr
