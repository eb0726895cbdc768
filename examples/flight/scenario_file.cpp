#include "scenario_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "aircraft_parameters.hpp"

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

class Parser {
 public:
  explicit Parser(std::string filename) : filename_(std::move(filename)) {}

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw ScenarioError(filename_ + ":" + std::to_string(line) + ": error: " + message);
  }

  double number(const Line& l, std::size_t i) const {
    const std::string& w = l.words[i];
    double value = 0.0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(value))
      fail(l.number, "'" + w + "' is not a number (argument " + std::to_string(i) + " of '" +
                         l.words[0] + "')");
    return value;
  }

  double positive(const Line& l, std::size_t i) const {
    const double v = number(l, i);
    if (v <= 0.0) fail(l.number, "'" + l.words[0] + "' needs a positive value, got " + l.words[i]);
    return v;
  }

  void arity(const Line& l, std::size_t min, std::size_t max) const {
    const std::size_t n = l.words.size() - 1;
    if (n < min || n > max) {
      const std::string expected =
          min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max);
      fail(l.number,
           "'" + l.words[0] + "' takes " + expected + " argument(s), got " + std::to_string(n));
    }
  }

  void once(const Line& l) {
    if (!seen_.insert(l.words[0]).second) fail(l.number, "'" + l.words[0] + "' given twice");
  }

  Scenario parse(std::istream& in) {
    Scenario s;
    std::optional<double> speed;
    std::vector<SegmentSpec> segments;
    std::string text;
    int line_number = 0;
    while (std::getline(in, text)) {
      ++line_number;
      const std::size_t hash = text.find('#');
      if (hash != std::string::npos) text.erase(hash);
      Line l{line_number, {}, {}};
      std::istringstream words(text);
      for (std::string w; words >> w;) l.words.push_back(w);
      if (l.words.empty()) continue;
      const std::size_t key_end = text.find(l.words[0]) + l.words[0].size();
      l.rest = text.substr(key_end);
      l.rest.erase(0, l.rest.find_first_not_of(" \t"));
      l.rest.erase(l.rest.find_last_not_of(" \t\r") + 1);
      const std::string& key = l.words[0];

      if (!segments.empty() && !segments.back().amount && (key == "line" || key == "arc"))
        fail(l.number, "no segment can follow the open-ended segment of line " +
                           std::to_string(segments.back().line));

      if (key == "name") {
        once(l), arity(l, 1, 1);
        s.name = l.words[1];
      } else if (key == "description") {
        once(l);
        s.description = l.rest;
      } else if (key == "duration") {
        once(l), arity(l, 1, 1);
        s.duration = positive(l, 1);
      } else if (key == "airspeed") {
        once(l), arity(l, 1, 1);
        s.airspeed = positive(l, 1);
      } else if (key == "speed") {
        arity(l, 1, 1);
        speed = positive(l, 1);
      } else if (key == "line") {
        arity(l, 0, 1);
        segments.push_back({l.number, false, Turn::left, 0.0, std::nullopt, speed.value_or(0.0)});
        if (l.words.size() == 2) segments.back().amount = positive(l, 1);
      } else if (key == "arc") {
        arity(l, 2, 3);
        static const std::map<std::string, Turn> turns{
            {"left", Turn::left}, {"right", Turn::right}, {"up", Turn::up}, {"down", Turn::down}};
        const auto t = turns.find(l.words[1]);
        if (t == turns.end())
          fail(l.number, "arc direction must be left, right, up or down, got '" + l.words[1] + "'");
        segments.push_back(
            {l.number, true, t->second, positive(l, 2), std::nullopt, speed.value_or(0.0)});
        if (l.words.size() == 4) segments.back().amount = positive(l, 3);
      } else if (key == "failure") {
        once(l), arity(l, 2, 2);
        static const std::map<std::string, int> surfaces{
            {"aileron", 0}, {"elevator", 1}, {"rudder", 2}};
        const auto f = surfaces.find(l.words[1]);
        if (f == surfaces.end())
          fail(l.number,
               "failed surface must be aileron, elevator or rudder, got '" + l.words[1] + "'");
        s.failure = Failure{f->second, number_nonnegative(l, 2)};
      } else if (key == "level-flight") {
        once(l), arity(l, 2, 2);
        s.level_flight = LevelFlight{number_nonnegative(l, 1), number(l, 2)};
      } else if (key == "obstacle") {
        arity(l, 5, 5);
        if (static_cast<int>(s.obstacles.size()) == max_obstacles)
          fail(l.number,
               "at most " + std::to_string(max_obstacles) + " obstacles (the solver's NO)");
        s.obstacles.push_back(
            {{number(l, 2), number(l, 3), number(l, 4)}, positive(l, 5), number_nonnegative(l, 1)});
      } else if (key == "best-escape") {
        arity(l, 2, 2);
        s.escapes.push_back({obstacle_index(l, s, 1, "best-escape"), positive(l, 2)});
      } else if (key == "position-weights-off") {
        once(l), arity(l, 3, 3);
        s.position_weights_off =
            PositionWeightsOff{number_nonnegative(l, 1), number(l, 2), positive(l, 3)};
      } else if (key == "wind") {
        once(l), arity(l, 3, 3);
        s.wind = {number(l, 1), number(l, 2), number(l, 3)};
      } else if (key == "qbeta") {
        once(l), arity(l, 1, 1);
        s.qbeta = number_nonnegative(l, 1);
      } else if (key == "envelope-slack-weights" || key == "obstacle-slack-weights") {
        once(l), arity(l, 1, 2);
        SlackWeights& w = key[0] == 'e' ? s.envelope_slack : s.obstacle_slack;
        w.l1 = number_nonnegative(l, 1);
        if (l.words.size() == 3) w.l2 = number_nonnegative(l, 2);
      } else if (key == "check") {
        arity(l, 1, 3);
        const auto c = check_kinds().find(l.words[1]);
        if (c == check_kinds().end()) fail(l.number, "unknown check '" + l.words[1] + "'");
        const int n_args = c->second.second;
        if (static_cast<int>(l.words.size()) - 2 != n_args)
          fail(l.number, "check '" + l.words[1] + "' takes " + std::to_string(n_args) +
                             " argument(s), got " + std::to_string(l.words.size() - 2));
        Check check{c->second.first, {}, l.rest};
        for (std::size_t i = 2; i < l.words.size(); ++i) check.args.push_back(number(l, i));
        if (check.kind == Check::Kind::obstacle_ratio)
          obstacle_index(l, s, 2, "check obstacle-ratio");
        if (check.kind == Check::Kind::escape_ratio) {
          const int k = obstacle_index(l, s, 2, "check escape-ratio");
          if (std::none_of(s.escapes.begin(), s.escapes.end(),
                           [k](const EscapeRequest& e) { return e.obstacle == k; }))
            fail(l.number, "check escape-ratio needs a 'best-escape " + l.words[2] + "' line before it");
        }
        if (check.kind == Check::Kind::rate_within_bound && !s.failure)
          fail(l.number, "check rate-within-bound needs a 'failure' line before it");
        s.checks.push_back(check);
      } else {
        fail(l.number, "unknown keyword '" + key + "'");
      }
    }

    const int end = std::max(line_number, 1);  // what is missing is reported at the last line
    if (s.name.empty()) fail(end, "missing 'name'");
    if (s.duration <= 0.0) fail(end, "missing 'duration'");
    if (s.airspeed <= 0.0) fail(end, "missing 'airspeed'");
    if (segments.empty()) fail(end, "the reference needs at least one 'line' or 'arc'");
    s.path = Path({0, 0, 0}, {1, 0, 0});
    for (const SegmentSpec& seg : segments) {
      const double v = seg.speed > 0.0 ? seg.speed : s.airspeed;
      // An open-ended last segment still needs a nominal size; it continues past it anyway.
      const double amount = seg.amount.value_or(seg.is_arc ? 360.0 : v * s.duration);
      try {
        if (seg.is_arc)
          s.path.add_arc(seg.turn, seg.radius, amount * aircraft::deg, v);
        else
          s.path.add_line(amount, v);
      } catch (const std::invalid_argument& e) {
        fail(seg.line, e.what());
      }
    }
    return s;
  }

 private:
  // The 0-based index of the obstacle numbered (from 1) by word i, declared before this line.
  int obstacle_index(const Line& l, const Scenario& s, std::size_t i, const std::string& what) const {
    const double k = number(l, i);
    if (k != std::floor(k) || k < 1 || k > static_cast<double>(s.obstacles.size()))
      fail(l.number, what + ": no obstacle number " + l.words[i] +
                         " (declare obstacles before their checks)");
    return static_cast<int>(k) - 1;
  }

  double number_nonnegative(const Line& l, std::size_t i) const {
    const double v = number(l, i);
    if (v < 0.0)
      fail(l.number, "'" + l.words[0] + "' needs a non-negative value, got " + l.words[i]);
    return v;
  }

  std::string filename_;
  std::set<std::string> seen_;
};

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
