#pragma once
// Shape-checked operations on the values of model expressions (matrices of graph expressions; a
// scalar is 1 x 1). Every mismatch is a diagnostic naming both shapes; a failed operation returns a
// poisoned value, on which later operations stay silent, so one mistake gives one error.
#include <functional>
#include <string>
#include <vector>

#include "expr/graph.hpp"
#include "expr/matrix.hpp"
#include "expr/op_table.hpp"
#include "model/diagnostics.hpp"

namespace ocpgen::model {

struct Value {
  expr::Matrix m;
  bool ok = true;

  static Value poison() { return {expr::Matrix(), false}; }
  static Value scalar(expr::Expr e) { return {expr::Matrix(1, 1, e), true}; }
  bool is_scalar() const { return m.rows() == 1 && m.cols() == 1; }
  bool is_constant() const;
  std::string shape() const;  // "3x1"
};

struct Argument {
  Value value;
  SourceLocation where;
};

class Operations {
 public:
  explicit Operations(Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

  // op is one of + - * / .* ./ ^
  Value binary(const std::string& op, const Value& a, const Value& b, const SourceLocation& where);
  Value negate(const Value& a);
  // lt, le, gt, ge, eq of two scalars (1 or 0)
  Value compare(const std::string& op, const Value& a, const Value& b, const SourceLocation& where);
  // A built-in function (expr::builtin_info; docs/language.md); unknown names are reported with a hint.
  Value call(const std::string& name, const std::vector<Argument>& args, const SourceLocation& where);
  // [a, b, c]: scalars make a column vector, column vectors of one length make a matrix's columns.
  Value columns(const std::vector<Argument>& items);
  // [a; b; c]: blocks with the same number of columns, stacked.
  Value stack(const std::vector<Argument>& items);

  static const std::vector<std::string>& function_names();

 private:
  Value checked(Value v, const SourceLocation& where);  // reports constants that came out non-finite
  Value elementwise(const std::vector<Argument>& args, const SourceLocation& where, const std::string& name,
                    const std::function<expr::Expr(const std::vector<expr::Expr>&)>& f);
  Value call_entrywise(const expr::BuiltinInfo& f, const std::vector<Argument>& args, const SourceLocation& where);
  Value call_on_matrices(const expr::BuiltinInfo& f, const std::vector<Argument>& args, const SourceLocation& where);
  Value call_with_sizes(const expr::BuiltinInfo& f, const std::vector<Argument>& args, const SourceLocation& where);
  bool expect_count(const std::string& name, const std::vector<Argument>& args, std::size_t count,
                    const SourceLocation& where);

  Diagnostics& diagnostics_;
};

}  // namespace ocpgen::model
