// Malformed input must give diagnostics, never a crash: a stored corpus with the expected first
// error, and generated inputs (truncations of a real model, random bytes, deep nesting).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "model/parser.hpp"
#include "model_text.hpp"

namespace ocpgen::model {
namespace {

namespace fs = std::filesystem;
using testing::load_text;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Corpus, EveryBadModelGivesItsExpectedFirstError) {
  // Paths in messages are relative to the source tree, as a user running from there would see them.
  fs::current_path(OCPGEN_SOURCE_DIR);
  int files = 0;
  for (const auto& entry : fs::directory_iterator("tests/model/bad")) {
    if (entry.path().extension() != ".ocp") continue;
    ++files;
    const std::string path = fs::path("tests/model/bad") / entry.path().filename();
    std::string text = read(path);
    const std::string tag = "# expect: ";
    ASSERT_EQ(text.rfind(tag, 0), 0u) << path << " has no '# expect:' line";
    std::string expected = text.substr(tag.size(), text.find('\n') - tag.size());
    SourceFiles sources;
    Diagnostics diagnostics;
    EXPECT_FALSE(load_model(path, sources, diagnostics)) << path;
    ASSERT_TRUE(diagnostics.has_errors()) << path;
    const Diagnostic& first = diagnostics.all().front();
    EXPECT_EQ(fmt::format("{}:{}: {}", first.where.line, first.where.column, first.message), expected) << path;
  }
  EXPECT_GE(files, 10);
}

TEST(Corpus, EveryTruncationOfTheAircraftModelIsHandled) {
  const fs::path models = fs::path(OCPGEN_SOURCE_DIR) / "models";
  std::string text = read(models / "aircraft.ocp");
  ASSERT_GT(text.size(), 1000u);
  int rejected = 0;
  for (std::size_t cut = 0; cut < text.size(); cut += 61) {
    auto l = load_text(text.substr(0, cut), (models / "aircraft.ocp").string());
    if (!l.problem) {
      ++rejected;
      EXPECT_FALSE(l.report.empty());
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(Corpus, RandomBytesGiveErrorsNotCrashes) {
  std::mt19937 random(12345);
  for (int trial = 0; trial < 200; ++trial) {
    std::string garbage(1 + random() % 400, '\0');
    for (char& c : garbage) c = static_cast<char>(random() % 256);
    auto l = load_text(garbage);
    EXPECT_FALSE(l.problem);
    EXPECT_TRUE(l.diagnostics.has_errors());
    EXPECT_LE(l.diagnostics.error_count(), Diagnostics::max_errors);
  }
}

TEST(Corpus, DeepNestingIsAnErrorNotAStackOverflow) {
  for (const std::string& open : {std::string("("), std::string("["), std::string("-"), std::string("sqrt(")}) {
    std::string text = "state x\ncontrol u\nder x = " + std::string() ;
    for (int i = 0; i < 100000; ++i) text += open;
    text += "x\n";
    auto l = load_text(text);
    ASSERT_FALSE(l.problem);
    EXPECT_EQ(l.diagnostics.all().front().message, fmt::format("expression nested deeper than {} levels", max_nesting));
  }
}

TEST(Corpus, LongOperatorChainsAreBounded) {
  std::string text = "state x\ncontrol u\nder x = x";
  for (int i = 0; i < 100000; ++i) text += " + x";
  auto l = load_text(text + "\n");
  ASSERT_FALSE(l.problem);
  EXPECT_EQ(l.diagnostics.all().front().message, fmt::format("expression nested deeper than {} levels", max_nesting));
}

TEST(Corpus, ChainsInsideParenthesesCountAsNesting) {
  // Each level a chain of 200 links, its first operand the next level: a tree 200 x 100 deep that
  // overflowed the stack of the passes after the parser.
  std::string e = "x";
  for (int level = 0; level < 100; ++level) {
    std::string chain = "(" + e + ")";
    for (int i = 0; i < 200; ++i) chain += " + x";
    e = chain;
  }
  auto l = load_text("state x\ncontrol u\nder x = u\nlet y = " + e + "\n");
  ASSERT_FALSE(l.problem);
  EXPECT_EQ(l.diagnostics.all().front().message, fmt::format("expression nested deeper than {} levels", max_nesting));
  // The 80 kB line is quoted as a window around the caret, not whole.
  EXPECT_LT(l.report.size(), 1000u) << l.report.size();
  std::size_t quote = l.report.find("\n  ...") + 3, caret = l.report.find('^');
  std::size_t column = l.diagnostics.all().front().where.column;
  EXPECT_EQ(l.report.substr(quote, 3), "...");
  EXPECT_EQ(l.report[quote + (caret - l.report.find('\n', quote) - 3)], e[column - 9]) << l.report;
}

TEST(Corpus, LoopsNestedDeeplyAreBounded) {
  std::string text = "state x\ncontrol u\nder x = u\n";
  for (int i = 0; i < 100000; ++i) text += "for i in 0..0 {\n";
  for (int i = 0; i < 100000; ++i) text += "}\n";
  auto l = load_text(text);
  ASSERT_FALSE(l.problem);
  EXPECT_EQ(l.diagnostics.all().front().message, fmt::format("loops nested deeper than {} levels", max_nesting));
  EXPECT_EQ(l.diagnostics.all().front().where.line, 4 + max_nesting);
}

TEST(Corpus, DeepLetChainsAreBounded) {
  std::string text = "state x\ncontrol u\nder x = a0\n";
  for (int i = 0; i < 5000; ++i) text += fmt::format("let a{} = a{} + 1\n", i, i + 1);
  text += "let a5000 = u\n";
  auto l = load_text(text);
  ASSERT_FALSE(l.problem);
  EXPECT_EQ(l.diagnostics.all().front().message, fmt::format("definitions nested deeper than {} levels", max_nesting));
}

}  // namespace
}  // namespace ocpgen::model
