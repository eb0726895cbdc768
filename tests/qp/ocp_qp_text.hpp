#pragma once
// Reader for the ocpqp-text format of tests/qp/data/README.md (test and benchmark support, host
// code: allocates and throws). Entries are kept by name: file-level ones in `global`, the ones
// after the k-th `STAGE` header in `stages[k]`.
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::qp::test {

struct TextEntry {
  int rows = 0, cols = 0;
  std::vector<double> values;  // row-major
  double operator()(int i, int j = 0) const { return values.at(i * cols + j); }
};
using TextEntries = std::map<std::string, TextEntry>;

struct OcpQpText {
  TextEntries global;
  std::vector<TextEntries> stages;
};

inline OcpQpText read_ocpqp_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  OcpQpText out;
  std::string token;
  while (in >> token) {
    if (token[0] == '#') {
      std::getline(in, token);
      continue;
    }
    if (token == "FORMAT") {
      std::getline(in, token);
      continue;
    }
    if (token == "END") break;
    TextEntry e;
    if (!(in >> e.rows >> e.cols)) throw std::runtime_error("bad entry header " + token);
    e.values.resize(static_cast<std::size_t>(e.rows) * e.cols);
    for (double& v : e.values) {
      std::string number;
      in >> number;
      v = std::strtod(number.c_str(), nullptr);
    }
    if (!in) throw std::runtime_error("truncated entry " + token);
    if (token == "STAGE") out.stages.emplace_back();
    (out.stages.empty() ? out.global : out.stages.back())[token] = std::move(e);
  }
  return out;
}

inline const TextEntry& entry(const TextEntries& entries, const std::string& name) {
  auto it = entries.find(name);
  if (it == entries.end()) throw std::runtime_error("missing entry " + name);
  return it->second;
}

template <class M>
void copy_entry(const TextEntries& entries, const std::string& name, M& m) {
  const TextEntry& e = entry(entries, name);
  if (e.rows != m.rows() || (m.cols() != 1 && e.cols != m.cols()))
    throw std::runtime_error("size mismatch in " + name);
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) m(i, j) = static_cast<typename M::Scalar>(e(i, j));
}

// Fills qp from the file; stage k < dm.N takes the file's stage source(k) (so a longer horizon can
// repeat stages), stage dm.N the file's terminal stage. The file names the fields as
// for_each_field does, except the soft-row indices (`idxs_g`).
template <Dims dm, class Source>
void fill_ocp_qp(const OcpQpText& text, OcpQp<dm>& qp, Source source) {
  for_each_field(qp, [&](const FieldTag& tag, auto& field) {
    const std::string name = tag.name;
    if (name == "x0") return copy_entry(text.global, name, field);
    const TextEntries& stage =
        tag.stage == dm.N ? text.stages.back() : text.stages.at(source(tag.stage));
    copy_entry(stage, name == "idxs" ? "idxs_g" : name, field);
  });
}

// The aircraft QP of tests/qp/data, and its horizon-N variants built by repeating stages.
inline constexpr Dims aircraft_dims(int N) { return Dims{N, 22, 4, 4, 4, 8, 7, 7, 7}; }
inline const char* aircraft_qp_path() { return OCPGEN_QP_DATA_DIR "/aircraft_N20.txt"; }
inline const char* aircraft_solution_path() {
  return OCPGEN_QP_DATA_DIR "/aircraft_N20_hpipm_sol.txt";
}

template <Dims dm>
void fill_aircraft_qp(const OcpQpText& text, OcpQp<dm>& qp) {
  const int n_file = static_cast<int>(text.stages.size()) - 1;
  fill_ocp_qp(text, qp, [n_file](int k) { return k % n_file; });
}

// The aircraft QP read from tests/qp/data into a heap object (an OcpQp is too large for a stack).
template <Dims dm>
std::unique_ptr<OcpQp<dm>> read_aircraft_qp() {
  auto qp = std::make_unique<OcpQp<dm>>();
  fill_aircraft_qp(read_ocpqp_text(aircraft_qp_path()), *qp);
  return qp;
}

}  // namespace ocpgen::qp::test
