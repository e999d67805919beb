// Reads `world:` (the initial situation) and `script:` (its changes) of a scenario file.
#include "testing/scenario_read.hpp"
#include "testing/yaml_util.hpp"

#include <cctype>

namespace libero::testing {

namespace {

std::optional<GameState> gameStateFromText(const std::string& s) {
  for (auto g : {GameState::Initial, GameState::Ready, GameState::Set, GameState::Playing,
                 GameState::Finished}) {
    std::string n(toString(g));
    for (auto& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (n == s) return g;
  }
  return std::nullopt;
}

std::optional<std::vector<Pose2>> poses(const YAML::Node& n, const std::string& file,
                                        const std::string& what, Diagnostics& diag) {
  if (!n.IsSequence()) {
    diag.error(at(file, n), what + " is a list of poses [[x, y, theta], ...]");
    return std::nullopt;
  }
  std::vector<Pose2> out;
  for (const auto& e : n) {
    auto p = pose(e, file, "each of " + what, diag);
    if (!p) return std::nullopt;
    out.push_back(*p);
  }
  return out;
}

const std::vector<std::string>& worldKeys() {
  static const std::vector<std::string> k{
      "self",  "ball",      "ball_velocity", "ball_seen", "teammates",   "opponents", "game_state",
      "score", "time_left", "penalized",     "fallen",    "kickoff_own", "half",      "team_ball"};
  return k;
}

// One world key into the patch; false if `key` is not a world key.
bool readWorldKey(const std::string& key, const YAML::Node& v, const std::string& file,
                  WorldPatch& p, Diagnostics& diag) {
  if (key == "self")
    p.self = pose(v, file, "self", diag);
  else if (key == "ball")
    p.ball = vec2(v, file, "ball", diag);
  else if (key == "team_ball")
    p.teamBall = vec2(v, file, "team_ball", diag);
  else if (key == "ball_velocity")
    p.ballVelocity = vec2(v, file, "ball_velocity", diag);
  else if (key == "ball_seen")
    p.ballSeen = boolean(v, file, "ball_seen", diag);
  else if (key == "teammates")
    p.teammates = poses(v, file, "teammates", diag);
  else if (key == "opponents")
    p.opponents = poses(v, file, "opponents", diag);
  else if (key == "game_state") {
    auto g = v.IsScalar() ? gameStateFromText(v.Scalar()) : std::nullopt;
    if (!g)
      diag.error(at(file, v), "game_state is initial, ready, set, playing or finished",
                 v.IsScalar()
                     ? didYouMean(v.Scalar(), {"initial", "ready", "set", "playing", "finished"})
                     : "");
    p.gameState = g;
  } else if (key == "score") {
    auto s = vec2(v, file, "score (own, opponent)", diag);
    if (s) p.scoreOwn = static_cast<int>(s->x()), p.scoreOpponent = static_cast<int>(s->y());
  } else if (key == "time_left")
    p.timeLeft = number(v, file, "time_left", diag);
  else if (key == "penalized")
    p.penalized = boolean(v, file, "penalized", diag);
  else if (key == "fallen")
    p.fallen = boolean(v, file, "fallen", diag);
  else if (key == "kickoff_own")
    p.kickoffOwn = boolean(v, file, "kickoff_own", diag);
  else if (key == "half") {
    if (auto h = number(v, file, "half", diag)) p.half = static_cast<int>(*h);
  } else
    return false;
  return true;
}

}  // namespace

void readWorld(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag) {
  if (!n.IsMap()) {
    diag.error(at(file, n), "world is a map of the initial situation (self, ball, opponents, ...)");
    return;
  }
  std::vector<std::string> allowed = worldKeys();
  allowed.push_back("number");
  allowed.push_back("others");
  // An unknown key is reported and skipped: the other keys are still read and checked.
  checkKeys(n, allowed, file, "world", diag);
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "number") {
      auto v = number(kv.second, file, "number", diag);
      if (v && (*v < 1 || *v > 7))
        diag.error(at(file, kv.second), "number is a player number 1..7");
      else if (v)
        d.setup.number = static_cast<int>(*v);
    } else if (key == "others") {
      const std::string o = kv.second.Scalar();
      if (o == "still")
        d.setup.others = Others::Still;
      else if (o == "simple")
        d.setup.others = Others::Simple;
      else
        diag.error(at(file, kv.second), "others is still or simple",
                   didYouMean(o, {"still", "simple"}));
    } else {
      readWorldKey(key, kv.second, file, d.setup.world, diag);
    }
  }
}

void readScript(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag) {
  if (!n.IsSequence()) {
    diag.error(at(file, n),
               "script is a list of {at: SECONDS, set: {...}} or {tick: N, set: {...}}");
    return;
  }
  for (const auto& e : n) {
    if (!e.IsMap() || !checkKeys(e, {"at", "tick", "set"}, file, "a script step", diag)) {
      if (!e.IsMap()) diag.error(at(file, e), "a script step is {at: SECONDS, set: {...}}");
      continue;
    }
    ScriptStep s;
    s.where = at(file, e);
    if (e["at"] && e["tick"])
      diag.error(at(file, e["tick"]), "a script step has either 'at' or 'tick'");
    if (e["at"]) {
      if (auto v = number(e["at"], file, "at", diag)) s.time = *v;
    } else if (e["tick"]) {
      if (auto v = number(e["tick"], file, "tick", diag)) s.tick = static_cast<int>(*v);
    } else {
      diag.error(s.where, "a script step needs 'at' (seconds) or 'tick'");
    }
    if (!e["set"] || !e["set"].IsMap()) {
      diag.error(s.where, "a script step needs 'set': a map of world fields and blackboard keys");
      continue;
    }
    for (const auto& kv : e["set"]) {
      const std::string key = kv.first.Scalar();
      if (readWorldKey(key, kv.second, file, s.world, diag)) continue;
      ScriptStep::Assignment a;
      a.key = key;
      a.where = at(file, kv.first);
      auto t = literalText(kv.second);
      if (!t) {
        diag.error(at(file, kv.second),
                   "the value of '" + key + "' must be a scalar, [x, y] or [x, y, theta]");
        continue;
      }
      a.text = *t;
      s.blackboard.push_back(std::move(a));
    }
    d.script.push_back(std::move(s));
  }
}

}  // namespace libero::testing
