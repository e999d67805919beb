// Reads `mocks:` of a scenario file: which skills are replaced, their results and motions.
#include "testing/scenario_read.hpp"
#include "testing/yaml_util.hpp"

#include <cctype>
#include <cmath>

namespace libero::testing {

namespace {

std::optional<Status> statusFromText(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "success") return Status::Success;
  if (s == "failure") return Status::Failure;
  if (s == "running") return Status::Running;
  return std::nullopt;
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

}  // namespace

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
      auto t = text(e["skill"], file, "skill", diag);
      if (!t) continue;  // reported: a mock of no skill would only be reported again
      m->skill = m->label = *t, m->where = at(file, e["skill"]);
    } else if (e["path"]) {
      auto t = text(e["path"], file, "path", diag);
      if (!t) continue;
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

}  // namespace libero::testing
