#pragma once
// A reference solution as CSV (one row per shooting node) or JSON (one object), numbers printed
// with 17 significant digits so that they read back to the same doubles.
//
// CSV: '#'-comment lines with the statistics, then the header
//   k, x_0..x_{nx-1}, u_0.., sl_0.., su_0.., pi_0..pi_{nx-1}, lam_h_0..
// Row k holds node k: u is empty at k = N, whose sl, su, lam_h are the terminal ones (columns beyond
// a node's own count are empty). pi of row k is the multiplier of the row that defines x_k
// (x_0 = x0 for k = 0, continuity of interval k-1 otherwise).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ocpgen_reference/solution.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace ocpgen::reference {

namespace detail {

inline std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : "nan"; }
inline std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : "null"; }

template <std::size_t n>
std::string json_array(const std::array<double, n>& a) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + json_number(a[i]);
  return s + "]";
}

template <std::size_t n>
std::string json_rows(const std::vector<std::array<double, n>>& rows) {
  std::string s = "[";
  for (std::size_t k = 0; k < rows.size(); ++k) s += (k ? ",\n    " : "\n    ") + json_array(rows[k]);
  return s + (rows.empty() ? "]" : "\n  ]");
}

// `count` cells named prefix_j; the first `used` hold values[j], the rest stay empty.
inline void csv_cells(std::string& line, int count, int used, const double* values) {
  for (int j = 0; j < count; ++j) {
    line += ',';
    if (j < used) line += number(values[j]);
  }
}

inline void csv_names(std::string& line, const char* prefix, int count) {
  for (int j = 0; j < count; ++j) line += fmt::format(",{}_{}", prefix, j);
}

}  // namespace detail

template <OcpModel M>
void write_csv(std::ostream& out, const Solution<M>& s) {
  constexpr int ns = std::max(M::nsh, M::nshN), nhmax = std::max(M::nh, M::nhN);
  out << fmt::format("# status={} converged={} iterations={} objective={} cpu_time={}\n", s.status_name,
                     s.converged ? 1 : 0, s.iterations, detail::number(s.objective),
                     detail::number(s.cpu_time));
  std::string header = "k";
  detail::csv_names(header, "x", M::nx);
  detail::csv_names(header, "u", M::nu);
  detail::csv_names(header, "sl", ns);
  detail::csv_names(header, "su", ns);
  detail::csv_names(header, "pi", M::nx);
  detail::csv_names(header, "lam_h", nhmax);
  out << header << "\n";
  for (int k = 0; k <= M::N && static_cast<std::size_t>(k) < s.x.size(); ++k) {
    const bool stage = k < M::N;
    std::string line = std::to_string(k);
    detail::csv_cells(line, M::nx, M::nx, s.x[k].data());
    detail::csv_cells(line, M::nu, stage ? M::nu : 0, stage ? s.u[k].data() : nullptr);
    detail::csv_cells(line, ns, stage ? M::nsh : M::nshN, stage ? s.sl[k].data() : s.slN.data());
    detail::csv_cells(line, ns, stage ? M::nsh : M::nshN, stage ? s.su[k].data() : s.suN.data());
    detail::csv_cells(line, M::nx, M::nx, s.pi[k].data());
    detail::csv_cells(line, nhmax, stage ? M::nh : M::nhN, stage ? s.lam_h[k].data() : s.lam_hN.data());
    out << line << "\n";
  }
}

template <OcpModel M>
void write_json(std::ostream& out, const Solution<M>& s) {
  out << "{\n";
  out << fmt::format("  \"status\": \"{}\",\n  \"converged\": {},\n  \"iterations\": {},\n", s.status_name,
                     s.converged ? "true" : "false", s.iterations);
  out << fmt::format("  \"objective\": {},\n  \"cpu_time\": {},\n", detail::json_number(s.objective),
                     detail::json_number(s.cpu_time));
  out << fmt::format("  \"N\": {},\n  \"dt\": {},\n", M::N, detail::json_number(M::dt));
  out << "  \"x\": " << detail::json_rows(s.x) << ",\n";
  out << "  \"u\": " << detail::json_rows(s.u) << ",\n";
  out << "  \"sl\": " << detail::json_rows(s.sl) << ",\n";
  out << "  \"su\": " << detail::json_rows(s.su) << ",\n";
  out << "  \"slN\": " << detail::json_array(s.slN) << ",\n";
  out << "  \"suN\": " << detail::json_array(s.suN) << ",\n";
  out << "  \"pi\": " << detail::json_rows(s.pi) << ",\n";
  out << "  \"lam_h\": " << detail::json_rows(s.lam_h) << ",\n";
  out << "  \"lam_hN\": " << detail::json_array(s.lam_hN) << "\n";
  out << "}\n";
}

}  // namespace ocpgen::reference
