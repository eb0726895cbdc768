#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <ocpgen_reference/input_files.hpp>
#include <sstream>

namespace ocpgen::reference {
namespace {

std::string without_comment(const std::string& line) { return line.substr(0, line.find('#')); }

double to_number(const std::string& token) {
  double v = 0.0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, v);
  if (ec != std::errc() || ptr != end) throw std::invalid_argument("not a number: '" + token + "'");
  return v;
}

bool is_separator(char c) { return c == ',' || c == ';' || std::isspace(static_cast<unsigned char>(c)); }

// The non-empty tokens of a line, separated by commas, semicolons or white space.
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::string current;
  for (const char c : line + ' ') {
    if (!is_separator(c)) {
      current += c;
    } else if (!current.empty()) {
      out.push_back(current);
      current.clear();
    }
  }
  return out;
}

// The cells of a CSV line, split at commas only and trimmed; empty cells are kept.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) {
    const auto first = cell.find_first_not_of(" \t\r"), last = cell.find_last_not_of(" \t\r");
    out.push_back(first == std::string::npos ? std::string() : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::vector<double> parse_numbers(const std::string& text) {
  std::vector<double> numbers;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    for (const std::string& t : tokens(without_comment(line))) numbers.push_back(to_number(t));
  return numbers;
}

std::vector<ParameterOverride> parse_parameter_overrides(const std::string& text) {
  std::vector<ParameterOverride> overrides;
  std::istringstream in(text);
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::vector<std::string> t = tokens(without_comment(line));
    if (t.empty()) continue;
    if (t.size() < 3)
      throw std::invalid_argument("parameter line " + std::to_string(line_number) +
                                  ": need node index value...");
    ParameterOverride o;
    o.node = t[0] == "*" || t[0] == "all" ? -1 : static_cast<int>(to_number(t[0]));
    o.index = static_cast<int>(to_number(t[1]));
    for (std::size_t i = 2; i < t.size(); ++i) o.values.push_back(to_number(t[i]));
    overrides.push_back(o);
  }
  return overrides;
}

int Table::column(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return static_cast<int>(c);
  return -1;
}

Table parse_table(const std::string& text) {
  Table table;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::string content = without_comment(line);
    if (content.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> row_cells = cells(content);
    if (table.header.empty()) {
      table.header = std::move(row_cells);
      continue;
    }
    if (row_cells.size() != table.header.size())
      throw std::invalid_argument("a CSV row has " + std::to_string(row_cells.size()) +
                                  " cells, the header " + std::to_string(table.header.size()));
    std::vector<double> row;
    for (const std::string& cell : row_cells) row.push_back(cell.empty() ? std::nan("") : to_number(cell));
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ocpgen::reference
