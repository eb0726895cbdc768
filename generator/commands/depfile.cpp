#include "commands/depfile.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ocpgen::cli {
namespace {

// A path in Makefile syntax: absolute, spaces and '#' escaped, '$' doubled.
std::string make_path(const std::string& path) {
  std::string out;
  for (char c : std::filesystem::absolute(path).lexically_normal().string()) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

void write_depfile(const std::string& depfile, const std::vector<std::string>& outputs,
                   const std::vector<std::string>& inputs) {
  std::string text;
  for (const std::string& o : outputs) {
    if (!text.empty()) text += ' ';
    text += make_path(o);
  }
  text += ":";
  for (const std::string& i : inputs) {
    text += " \\\n  ";
    text += make_path(i);
  }
  text += "\n";
  std::ofstream out(depfile, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write the depfile " + depfile);
}

}  // namespace ocpgen::cli
