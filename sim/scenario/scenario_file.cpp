#include "scenario_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "airframe.hpp"

namespace flight {

namespace {

struct Line {
  int number;
  std::vector<std::string> words;
  std::string rest;  // the text after the keyword, for descriptions and reports
};

struct SegmentSpec {
  int line;
  bool is_arc;
  Turn turn;
  double radius;
  std::optional<double> amount;  // length (m) or sweep (deg); absent only on the last segment
  double speed;
};

const std::map<std::string, std::pair<Check::Kind, int>>& check_kinds() {
  static const std::map<std::string, std::pair<Check::Kind, int>> kinds{
      {"final-distance", {Check::Kind::final_distance, 1}},
      {"final-heading", {Check::Kind::final_heading, 1}},
      {"inverted", {Check::Kind::inverted, 1}},
      {"upright-at-end", {Check::Kind::upright_at_end, 1}},
      {"wings-level-within", {Check::Kind::wings_level_within, 2}},
      {"altitude-loss-below", {Check::Kind::altitude_loss_below, 1}},
      {"rate-within-bound", {Check::Kind::rate_within_bound, 0}},
      {"obstacle-ratio", {Check::Kind::obstacle_ratio, 2}},
      {"envelope-within", {Check::Kind::envelope_within, 1}},
      {"solver-success", {Check::Kind::solver_success, 0}},
      {"escape-ratio", {Check::Kind::escape_ratio, 2}},
  };
  return kinds;
}

// Splits a line into its words, the comment removed; `rest` is the text after the keyword.
Line split(const std::string& raw, int number) {
  std::string text = raw.substr(0, raw.find('#'));
  Line l{number, {}, {}};
  std::istringstream words(text);
  for (std::string w; words >> w;) l.words.push_back(w);
  if (l.words.empty()) return l;
  l.rest = text.substr(text.find(l.words[0]) + l.words[0].size());
  l.rest.erase(0, l.rest.find_first_not_of(" \t"));
  l.rest.erase(l.rest.find_last_not_of(" \t\r") + 1);
  return l;
}

class Parser;

// One statement of the format (docs/scenarios.md): its keyword, how many arguments it takes,
// whether it may appear more than once, and what it does to the scenario.
struct Directive {
  const char* keyword;
  std::size_t min_args, max_args;
  bool once;
  void (Parser::*apply)(const Line&);
};

inline constexpr std::size_t any_count = std::numeric_limits<std::size_t>::max();

class Parser {
 public:
  explicit Parser(std::string filename) : filename_(std::move(filename)) {}

  Scenario parse(std::istream& in);

 private:
  static const std::array<Directive, 17> directives;

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw ScenarioError(filename_ + ":" + std::to_string(line) + ": error: " + message);
  }

  void dispatch(const Line& l);
  Scenario finish(int last_line);

  double number(const Line& l, std::size_t i) const;
  double positive(const Line& l, std::size_t i) const;
  double number_nonnegative(const Line& l, std::size_t i) const;
  int obstacle_index(const Line& l, std::size_t i, const std::string& what) const;
  void arity(const Line& l, const Directive& d) const;

  void name(const Line& l) { s_.name = l.words[1]; }
  void description(const Line& l) { s_.description = l.rest; }
  void duration(const Line& l) { s_.duration = positive(l, 1); }
  void airspeed(const Line& l) { s_.airspeed = positive(l, 1); }
  void speed(const Line& l) { speed_ = positive(l, 1); }
  void line(const Line& l);
  void arc(const Line& l);
  void failure(const Line& l);
  void level_flight(const Line& l) {
    s_.level_flight = LevelFlight{number_nonnegative(l, 1), number(l, 2)};
  }
  void obstacle(const Line& l);
  void best_escape(const Line& l) {
    s_.escapes.push_back({obstacle_index(l, 1, "best-escape"), positive(l, 2)});
  }
  void position_weights_off(const Line& l) {
    s_.position_weights_off =
        PositionWeightsOff{number_nonnegative(l, 1), number(l, 2), positive(l, 3)};
  }
  void wind(const Line& l) { s_.wind = {number(l, 1), number(l, 2), number(l, 3)}; }
  void qbeta(const Line& l) { s_.qbeta = number_nonnegative(l, 1); }
  void envelope_slack_weights(const Line& l) { slack_weights(l, s_.envelope_slack); }
  void obstacle_slack_weights(const Line& l) { slack_weights(l, s_.obstacle_slack); }
  void slack_weights(const Line& l, SlackWeights& w) const;
  void check(const Line& l);

  std::string filename_;
  std::set<std::string> seen_;
  Scenario s_;
  std::optional<double> speed_;  // the reference speed of the segments that follow
  std::vector<SegmentSpec> segments_;
};

const std::array<Directive, 17> Parser::directives{{
    {"name", 1, 1, true, &Parser::name},
    {"description", 0, any_count, true, &Parser::description},
    {"duration", 1, 1, true, &Parser::duration},
    {"airspeed", 1, 1, true, &Parser::airspeed},
    {"speed", 1, 1, false, &Parser::speed},
    {"line", 0, 1, false, &Parser::line},
    {"arc", 2, 3, false, &Parser::arc},
    {"failure", 2, 2, true, &Parser::failure},
    {"level-flight", 2, 2, true, &Parser::level_flight},
    {"obstacle", 5, 5, false, &Parser::obstacle},
    {"best-escape", 2, 2, false, &Parser::best_escape},
    {"position-weights-off", 3, 3, true, &Parser::position_weights_off},
    {"wind", 3, 3, true, &Parser::wind},
    {"qbeta", 1, 1, true, &Parser::qbeta},
    {"envelope-slack-weights", 1, 2, true, &Parser::envelope_slack_weights},
    {"obstacle-slack-weights", 1, 2, true, &Parser::obstacle_slack_weights},
    {"check", 1, 3, false, &Parser::check},
}};

Scenario Parser::parse(std::istream& in) {
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    const Line l = split(text, ++line_number);
    if (!l.words.empty()) dispatch(l);
  }
  return finish(std::max(line_number, 1));  // what is missing is reported at the last line
}

void Parser::dispatch(const Line& l) {
  const std::string& key = l.words[0];
  if (!segments_.empty() && !segments_.back().amount && (key == "line" || key == "arc"))
    fail(l.number, "no segment can follow the open-ended segment of line " +
                       std::to_string(segments_.back().line));
  const auto d = std::find_if(directives.begin(), directives.end(),
                              [&](const Directive& x) { return key == x.keyword; });
  if (d == directives.end()) fail(l.number, "unknown keyword '" + key + "'");
  if (d->once && !seen_.insert(key).second) fail(l.number, "'" + key + "' given twice");
  arity(l, *d);
  (this->*(d->apply))(l);
}

Scenario Parser::finish(int last_line) {
  if (s_.name.empty()) fail(last_line, "missing 'name'");
  if (s_.duration <= 0.0) fail(last_line, "missing 'duration'");
  if (s_.airspeed <= 0.0) fail(last_line, "missing 'airspeed'");
  if (segments_.empty()) fail(last_line, "the reference needs at least one 'line' or 'arc'");
  s_.path = Path({0, 0, 0}, {1, 0, 0});
  for (const SegmentSpec& seg : segments_) {
    const double v = seg.speed > 0.0 ? seg.speed : s_.airspeed;
    // An open-ended last segment still needs a nominal size; it continues past it anyway.
    const double amount = seg.amount.value_or(seg.is_arc ? 360.0 : v * s_.duration);
    try {
      if (seg.is_arc)
        s_.path.add_arc(seg.turn, seg.radius, amount * airframe::deg, v);
      else
        s_.path.add_line(amount, v);
    } catch (const std::invalid_argument& e) {
      fail(seg.line, e.what());
    }
  }
  return s_;
}

double Parser::number(const Line& l, std::size_t i) const {
  const std::string& w = l.words[i];
  double value = 0.0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
  if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(value))
    fail(l.number, "'" + w + "' is not a number (argument " + std::to_string(i) + " of '" +
                       l.words[0] + "')");
  return value;
}

double Parser::positive(const Line& l, std::size_t i) const {
  const double v = number(l, i);
  if (v <= 0.0) fail(l.number, "'" + l.words[0] + "' needs a positive value, got " + l.words[i]);
  return v;
}

double Parser::number_nonnegative(const Line& l, std::size_t i) const {
  const double v = number(l, i);
  if (v < 0.0) fail(l.number, "'" + l.words[0] + "' needs a non-negative value, got " + l.words[i]);
  return v;
}

// The 0-based index of the obstacle numbered (from 1) by word i, declared before this line.
int Parser::obstacle_index(const Line& l, std::size_t i, const std::string& what) const {
  const double k = number(l, i);
  if (k != std::floor(k) || k < 1 || k > static_cast<double>(s_.obstacles.size()))
    fail(l.number,
         what + ": no obstacle number " + l.words[i] + " (declare obstacles before their checks)");
  return static_cast<int>(k) - 1;
}

void Parser::arity(const Line& l, const Directive& d) const {
  const std::size_t n = l.words.size() - 1;
  if (n >= d.min_args && n <= d.max_args) return;
  const std::string expected = d.min_args == d.max_args
                                   ? std::to_string(d.min_args)
                                   : std::to_string(d.min_args) + " to " + std::to_string(d.max_args);
  fail(l.number, "'" + l.words[0] + "' takes " + expected + " argument(s), got " + std::to_string(n));
}

void Parser::line(const Line& l) {
  segments_.push_back({l.number, false, Turn::left, 0.0, std::nullopt, speed_.value_or(0.0)});
  if (l.words.size() == 2) segments_.back().amount = positive(l, 1);
}

void Parser::arc(const Line& l) {
  static const std::map<std::string, Turn> turns{
      {"left", Turn::left}, {"right", Turn::right}, {"up", Turn::up}, {"down", Turn::down}};
  const auto t = turns.find(l.words[1]);
  if (t == turns.end())
    fail(l.number, "arc direction must be left, right, up or down, got '" + l.words[1] + "'");
  segments_.push_back({l.number, true, t->second, positive(l, 2), std::nullopt, speed_.value_or(0.0)});
  if (l.words.size() == 4) segments_.back().amount = positive(l, 3);
}

void Parser::failure(const Line& l) {
  static const std::map<std::string, int> surfaces{{"aileron", 0}, {"elevator", 1}, {"rudder", 2}};
  const auto f = surfaces.find(l.words[1]);
  if (f == surfaces.end())
    fail(l.number, "failed surface must be aileron, elevator or rudder, got '" + l.words[1] + "'");
  s_.failure = Failure{f->second, number_nonnegative(l, 2)};
}

void Parser::obstacle(const Line& l) {
  if (static_cast<int>(s_.obstacles.size()) == max_obstacles)
    fail(l.number, "at most " + std::to_string(max_obstacles) + " obstacles (the solver's NO)");
  s_.obstacles.push_back(
      {{number(l, 2), number(l, 3), number(l, 4)}, positive(l, 5), number_nonnegative(l, 1)});
}

void Parser::slack_weights(const Line& l, SlackWeights& w) const {
  w.l1 = number_nonnegative(l, 1);
  if (l.words.size() == 3) w.l2 = number_nonnegative(l, 2);
}

// A check names its kind, which fixes its argument count; the obstacle it refers to (and the
// best escape or failure it measures) must be declared before it.
void Parser::check(const Line& l) {
  const auto c = check_kinds().find(l.words[1]);
  if (c == check_kinds().end()) fail(l.number, "unknown check '" + l.words[1] + "'");
  const int n_args = c->second.second;
  if (static_cast<int>(l.words.size()) - 2 != n_args)
    fail(l.number, "check '" + l.words[1] + "' takes " + std::to_string(n_args) +
                       " argument(s), got " + std::to_string(l.words.size() - 2));
  Check check{c->second.first, {}, l.rest};
  for (std::size_t i = 2; i < l.words.size(); ++i) check.args.push_back(number(l, i));
  if (check.kind == Check::Kind::obstacle_ratio) obstacle_index(l, 2, "check obstacle-ratio");
  if (check.kind == Check::Kind::escape_ratio) {
    const int k = obstacle_index(l, 2, "check escape-ratio");
    if (std::none_of(s_.escapes.begin(), s_.escapes.end(),
                     [k](const EscapeRequest& e) { return e.obstacle == k; }))
      fail(l.number, "check escape-ratio needs a 'best-escape " + l.words[2] + "' line before it");
  }
  if (check.kind == Check::Kind::rate_within_bound && !s_.failure)
    fail(l.number, "check rate-within-bound needs a 'failure' line before it");
  s_.checks.push_back(check);
}

}  // namespace

Scenario parse_scenario(std::istream& in, const std::string& filename) {
  return Parser(filename).parse(in);
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string() + ": error: cannot open the scenario file");
  return parse_scenario(in, file.string());
}

}  // namespace flight
