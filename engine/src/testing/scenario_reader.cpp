// Reads a scenario file (syntax, keys and values; names are resolved in scenario_build.cpp).
#include "testing/probe.hpp"
#include "testing/scenario_data.hpp"
#include "testing/yaml_util.hpp"

#include <cmath>
#include <filesystem>

namespace libero::testing {

namespace {

namespace fs = std::filesystem;

std::string resolvePath(const std::string& scenarioFile, const std::string& p) {
  if (fs::path(p).is_absolute()) return p;
  return (fs::path(scenarioFile).parent_path() / p).lexically_normal().string();
}

std::optional<Status> statusFromText(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "success") return Status::Success;
  if (s == "failure") return Status::Failure;
  if (s == "running") return Status::Running;
  return std::nullopt;
}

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
      "score", "time_left", "penalized",     "fallen",    "kickoff_own", "half"};
  return k;
}

// One world key into the patch; false if `key` is not a world key.
bool readWorldKey(const std::string& key, const YAML::Node& v, const std::string& file,
                  WorldPatch& p, Diagnostics& diag) {
  if (key == "self")
    p.self = pose(v, file, "self", diag);
  else if (key == "ball")
    p.ball = vec2(v, file, "ball", diag);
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

void readRun(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag) {
  if (!n.IsMap()) {
    diag.error(at(file, n), "run is a map: {role: FILE} or {behavior: FILE, main: ID}");
    return;
  }
  if (!checkKeys(n, {"role", "behavior", "main", "tactics"}, file, "run", diag)) return;
  if (n["role"] && n["behavior"])
    diag.error(at(file, n["behavior"]), "run names either a role or a behavior, not both");
  if (!n["role"] && !n["behavior"]) diag.error(at(file, n), "run needs a role or a behavior");
  if (n["role"]) {
    if (auto r = text(n["role"], file, "role", diag))
      d.rolePath = resolvePath(file, *r), d.hasRole = true;
    d.nameWhere = at(file, n["role"]);
  }
  if (n["behavior"]) {
    const YAML::Node b = n["behavior"];
    if (b.IsSequence()) {
      for (const auto& e : b)
        if (auto t = text(e, file, "behavior", diag))
          d.behaviorFiles.push_back(resolvePath(file, *t));
    } else if (auto t = text(b, file, "behavior", diag)) {
      d.behaviorFiles.push_back(resolvePath(file, *t));
    }
  }
  if (n["main"]) {
    if (auto m = text(n["main"], file, "main", diag)) d.main = *m;
  }
  if (n["tactics"]) {
    if (auto t = text(n["tactics"], file, "tactics", diag)) d.tacticsPath = resolvePath(file, *t);
  }
}

void readWorld(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag) {
  if (!n.IsMap()) {
    diag.error(at(file, n), "world is a map of the initial situation (self, ball, opponents, ...)");
    return;
  }
  std::vector<std::string> allowed = worldKeys();
  allowed.push_back("number");
  allowed.push_back("others");
  if (!checkKeys(n, allowed, file, "world", diag)) return;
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

// motion: stand | {velocity: [vx, vy, omega]} | {walk_to: ball | [x, y, theta]}
//         | {kick: goal | own_goal | DEGREES, strength: 0.8}
void readMockMotion(const YAML::Node& n, const std::string& file, MockSpec& m, Diagnostics& diag) {
  using M = MockSpec::Motion;
  if (n.IsScalar() && n.Scalar() == "stand") {
    m.motion = M::Stand;
    return;
  }
  if (!n.IsMap() || n.size() == 0) {
    diag.error(
        at(file, n),
        "a mock's motion is stand, {velocity: [vx, vy, omega]}, {walk_to: ball} or {kick: goal}");
    return;
  }
  if (!checkKeys(n, {"velocity", "walk_to", "kick", "strength"}, file, "a mock motion", diag))
    return;
  if (n["velocity"]) {
    if (auto p = pose(n["velocity"], file, "velocity", diag))
      m.motion = M::Velocity, m.motionPose = *p;
  } else if (n["walk_to"]) {
    if (n["walk_to"].IsScalar() && n["walk_to"].Scalar() == "ball")
      m.motion = M::WalkToBall;
    else if (auto p = pose(n["walk_to"], file, "walk_to (ball or a pose)", diag))
      m.motion = M::WalkTo, m.motionPose = *p;
  } else if (n["kick"]) {
    const YAML::Node k = n["kick"];
    if (k.IsScalar() && k.Scalar() == "goal")
      m.motion = M::KickGoal;
    else if (k.IsScalar() && k.Scalar() == "own_goal")
      m.motion = M::KickOwnGoal;
    else if (auto a = number(k, file, "kick (goal, own_goal or degrees)", diag))
      m.motion = M::KickAngle, m.motionPose.theta = *a * M_PI / 180;
  } else {
    diag.error(at(file, n), "a mock motion needs velocity, walk_to or kick");
  }
  if (n["strength"])
    if (auto s = number(n["strength"], file, "strength", diag)) m.kickStrength = *s;
}

void readMocks(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag) {
  if (!n.IsSequence()) {
    diag.error(at(file, n),
               "mocks is a list of {skill: NAME, result: ...} or {path: PATTERN, result: ...}");
    return;
  }
  for (const auto& e : n) {
    if (!e.IsMap()) {
      diag.error(at(file, e), "a mock is {skill: NAME, result: [RUNNING, SUCCESS]}");
      continue;
    }
    if (!checkKeys(e, {"skill", "path", "result", "kind", "motion"}, file, "a mock", diag))
      continue;
    auto m = std::make_shared<MockSpec>();
    m->where = at(file, e);
    if (e["skill"] && e["path"])
      diag.error(at(file, e["path"]), "a mock replaces either a skill or a path");
    if (e["skill"]) {
      if (auto t = text(e["skill"], file, "skill", diag))
        m->skill = m->label = *t, m->where = at(file, e["skill"]);
    } else if (e["path"]) {
      if (auto t = text(e["path"], file, "path", diag))
        m->pattern = m->label = *t, m->where = at(file, e["path"]);
    } else {
      diag.error(m->where, "a mock needs 'skill' (a node kind) or 'path' (a node path pattern)");
      continue;
    }
    if (e["kind"]) {
      const std::string k = e["kind"].Scalar();
      if (k == "condition")
        m->category = NodeCategory::Condition;
      else if (k == "action")
        m->category = NodeCategory::Action;
      else
        diag.error(at(file, e["kind"]), "kind is action or condition",
                   didYouMean(k, {"action", "condition"}));
    }
    if (e["motion"]) readMockMotion(e["motion"], file, *m, diag);
    const YAML::Node r = e["result"];
    if (!r) {
      m->results = {Status::Success};
    } else if (r.IsSequence() && r.size() > 0) {
      for (const auto& s : r) {
        auto st = s.IsScalar() ? statusFromText(s.Scalar()) : std::nullopt;
        if (!st)
          diag.error(at(file, s), "a mock result is SUCCESS, FAILURE or RUNNING");
        else
          m->results.push_back(*st);
      }
    } else if (r.IsScalar()) {
      if (auto st = statusFromText(r.Scalar()))
        m->results = {*st};
      else
        m->lua = r.Scalar(), m->luaWhere = at(file, r);
    } else {
      diag.error(at(file, r),
                 "result is a list of statuses or a Lua expression returning 'success', 'failure' "
                 "or 'running'");
    }
    d.mocks.push_back(std::move(m));
  }
}

void readExpectations(const YAML::Node& n, const std::string& file, ScenarioData& d,
                      Diagnostics& diag) {
  if (!n.IsSequence()) {
    diag.error(at(file, n), "expect is a list of expectations");
    return;
  }
  for (const auto& e : n) {
    Expectation x;
    x.where = at(file, e);
    if (!e.IsMap()) {
      diag.error(x.where,
                 "an expectation is a map such as {eventually: {within: 3, active: \"*/Kick\"}}");
      continue;
    }
    static const std::vector<std::string> windows{"eventually", "always", "never"};
    std::string temporal;
    for (const char* k : {"at", "at_tick", "at_end", "eventually", "always", "never"})
      if (e[k]) temporal = temporal.empty() ? k : "*";
    if (temporal == "*") {
      diag.error(x.where,
                 "an expectation has one of at, at_tick, at_end, eventually, always, never");
      continue;
    }
    if (temporal == "at" || temporal == "at_tick") {
      auto v = number(e[temporal], file, temporal, diag);
      if (!v) continue;
      x.when = When::At;
      if (temporal == "at")
        x.at = *v;
      else
        x.atTick = static_cast<int>(*v);
      x.probe = parseProbe(e, file, {temporal}, diag);
    } else if (temporal.empty()) {
      x.when = When::AtEnd;
      x.probe = parseProbe(e, file, {}, diag);
    } else if (temporal == "at_end") {
      x.when = When::AtEnd;
      x.probe = parseProbe(e[temporal], file, {}, diag);
      checkKeys(e, {"at_end"}, file, "an at_end expectation", diag);
    } else {
      x.when = temporal == "eventually" ? When::Eventually
               : temporal == "always"   ? When::Always
                                        : When::Never;
      const YAML::Node body = e[temporal];
      checkKeys(e, {temporal}, file, "an expectation", diag);
      if (body.IsMap()) {
        if (body["within"])
          if (auto v = number(body["within"], file, "within", diag)) x.until = *v;
        if (body["after"])
          if (auto v = number(body["after"], file, "after", diag)) x.from = *v;
      }
      x.probe = parseProbe(body, file, {"within", "after"}, diag);
    }
    if (x.probe) d.expectations.push_back(std::move(x));
  }
}

}  // namespace

bool readScenario(const std::string& source, const std::string& path, ScenarioData& d,
                  Diagnostics& diag) {
  const std::size_t before = diag.size();
  d.file = path;
  YAML::Node root;
  try {
    root = YAML::Load(source);
  } catch (const YAML::Exception& e) {
    diag.error({path, e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + e.msg);
    return false;
  }
  if (!root.IsMap()) {
    diag.error(at(path, root), "a scenario file is a map starting with 'scenario: NAME'");
    return false;
  }
  static const std::vector<std::string> keys{"scenario", "run",   "params",  "flags",  "seed",
                                             "rate",     "world", "physics", "script", "mocks",
                                             "duration", "ticks", "expect"};
  checkKeys(root, keys, path, "a scenario", diag);
  if (!root["scenario"])
    diag.error({path, 1, 1}, "missing 'scenario: NAME'");
  else if (auto n = text(root["scenario"], path, "scenario", diag))
    d.name = *n;
  if (!root["run"])
    diag.error({path, 1, 1}, "missing 'run: {role: FILE}' or 'run: {behavior: FILE}'");
  else
    readRun(root["run"], path, d, diag);
  if (const auto p = root["params"]) {
    if (!p.IsMap())
      diag.error(at(path, p), "params maps parameter names to values");
    else
      for (const auto& kv : p) {
        auto t = literalText(kv.second);
        if (!t)
          diag.error(at(path, kv.second), "a parameter value is a scalar");
        else
          d.params[kv.first.Scalar()] = {*t, at(path, kv.first)};
      }
  }
  if (const auto f = root["flags"]) {
    if (!f.IsMap())
      diag.error(at(path, f), "flags maps director flag names to true or false");
    else
      for (const auto& kv : f)
        if (auto b = boolean(kv.second, path, "flag " + kv.first.Scalar(), diag))
          d.flags[kv.first.Scalar()] = {*b, at(path, kv.first)};
  }
  if (root["seed"]) {
    auto s = number(root["seed"], path, "seed", diag);
    if (s && *s >= 0)
      d.seed = static_cast<std::uint64_t>(*s);
    else if (s)
      diag.error(at(path, root["seed"]), "seed must not be negative");
  }
  if (root["rate"]) {
    auto r = number(root["rate"], path, "rate", diag);
    if (r && (*r <= 0 || *r > 1000))
      diag.error(at(path, root["rate"]), "rate is ticks per second, 1..1000");
    else if (r)
      d.rate = *r;
  }
  if (root["world"]) readWorld(root["world"], path, d, diag);
  if (root["physics"]) {
    d.physicsWhere = at(path, root["physics"]);
    if (auto p = text(root["physics"], path, "physics", diag)) d.physics = *p == "none" ? "" : *p;
  }
  if (root["script"]) readScript(root["script"], path, d, diag);
  if (root["mocks"]) readMocks(root["mocks"], path, d, diag);
  double duration = 10;
  if (root["duration"] && root["ticks"])
    diag.error(at(path, root["ticks"]), "give either duration (seconds) or ticks");
  if (root["duration"]) {
    auto v = number(root["duration"], path, "duration", diag);
    if (v && *v <= 0)
      diag.error(at(path, root["duration"]), "duration must be positive");
    else if (v)
      duration = *v;
  }
  d.ticks = static_cast<int>(std::lround(duration * d.rate));
  if (root["ticks"]) {
    auto v = number(root["ticks"], path, "ticks", diag);
    if (v && *v < 1)
      diag.error(at(path, root["ticks"]), "ticks must be at least 1");
    else if (v)
      d.ticks = static_cast<int>(*v);
  }
  if (!root["expect"])
    diag.error({path, 1, 1}, "missing 'expect:' (a scenario without expectations tests nothing)");
  else
    readExpectations(root["expect"], path, d, diag);
  if (!d.physics.empty() && root["rate"])
    diag.error(at(path, root["rate"]),
               "a physics runs at its own rate; rate is for the scripted world");
  if (!d.physics.empty() && !d.script.empty())
    diag.error(at(path, root["script"]),
               "a scenario has either scripted changes or physics, not both");
  return diag.size() == before;
}

}  // namespace libero::testing
