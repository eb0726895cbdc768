#pragma once
// The plain-text inputs of the reference's command line: number lists (x0), parameter overrides
// and CSV tables (an initial guess in write_csv's format). '#' starts a comment everywhere.
#include <fmt/format.h>

#include <ocpgen_reference/solution.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace ocpgen::reference {

// Numbers separated by commas, semicolons or white space.
std::vector<double> parse_numbers(const std::string& text);

// One line per override: `node index value...` sets p_node[index], p_node[index+1], ... ;
// node `*` (or `all`) means every node 0..N.
struct ParameterOverride {
  int node = -1;  // -1: every node
  int index = 0;
  std::vector<double> values;
};
std::vector<ParameterOverride> parse_parameter_overrides(const std::string& text);

// A CSV table: a header line of column names, then rows of numbers (empty cells are NaN).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 if absent
};
Table parse_table(const std::string& text);

std::string read_text_file(const std::string& path);

template <OcpModel M>
void apply_overrides(Parameters<M>& params, const std::vector<ParameterOverride>& overrides) {
  for (const ParameterOverride& o : overrides) {
    if (o.node < -1 || o.node > M::N) throw std::invalid_argument(fmt::format("no shooting node {}", o.node));
    if (o.index < 0 || o.index + static_cast<int>(o.values.size()) > M::np)
      throw std::invalid_argument(fmt::format("parameter entries {}..{} outside 0..{}", o.index,
                                              o.index + static_cast<int>(o.values.size()) - 1, M::np - 1));
    for (int k = 0; k <= M::N; ++k) {
      if (o.node != -1 && o.node != k) continue;
      for (std::size_t j = 0; j < o.values.size(); ++j) params[k][o.index + j] = o.values[j];
    }
  }
}

// x_i and u_i columns of a table with one row per node (write_csv's layout).
template <OcpModel M>
Guess<M> guess_from_table(const Table& table) {
  if (table.rows.size() != static_cast<std::size_t>(M::N + 1))
    throw std::invalid_argument(fmt::format("a guess needs {} rows, one per node", M::N + 1));
  auto column = [&](const char* prefix, int i) {
    const int c = table.column(fmt::format("{}_{}", prefix, i));
    if (c < 0) throw std::invalid_argument(fmt::format("the guess has no column {}_{}", prefix, i));
    return c;
  };
  Guess<M> guess = constant_guess<M>({});
  for (int i = 0; i < M::nx; ++i)
    for (int k = 0; k <= M::N; ++k) guess.x[k][i] = table.rows[k][column("x", i)];
  for (int i = 0; i < M::nu; ++i)
    for (int k = 0; k < M::N; ++k) guess.u[k][i] = table.rows[k][column("u", i)];
  return guess;
}

}  // namespace ocpgen::reference
