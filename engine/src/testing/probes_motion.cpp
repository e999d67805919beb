// Conditions on the body command of a tick: motion (its kind) and kick (its direction).
#include "testing/probe_kinds.hpp"
#include "testing/yaml_util.hpp"

#include <algorithm>
#include <cmath>

namespace libero::testing {

namespace {

// --- motion: kind ---------------------------------------------------------------------------

std::string describeCommand(const MotionCommand& c) {
  switch (c.body) {
    case MotionCommand::Body::None: return "no body command";
    case MotionCommand::Body::Velocity:
      if (c.velocity.norm() < 1e-9 && std::abs(c.turnRate) < 1e-9) return "stand (zero velocity)";
      return "walk (velocity " + shortNumber(c.velocity.x()) + ", " + shortNumber(c.velocity.y()) +
             " m/s, turn " + shortNumber(c.turnRate) + " rad/s)";
    case MotionCommand::Body::WalkTo:
      return "walk to (" + shortNumber(c.walkTarget.x) + ", " + shortNumber(c.walkTarget.y) + ", " +
             shortNumber(c.walkTarget.theta) + ")";
    case MotionCommand::Body::Kick:
      return "kick toward " + shortNumber(c.kickDirection * 180 / M_PI) + "° at strength " +
             shortNumber(c.kickStrength);
    case MotionCommand::Body::Special:
      return "special motion " + std::to_string(static_cast<int>(c.special));
  }
  return "?";
}

class MotionProbe final : public Probe {
 public:
  enum class Kind { None, Stand, Walk, WalkTo, Kick, Special };
  explicit MotionProbe(Kind k, std::string name) : kind_(k), name_(std::move(name)) {}
  static const std::vector<std::string>& names() {
    static const std::vector<std::string> n{"none", "stand", "walk", "walk_to", "kick", "special"};
    return n;
  }
  bool holds(const Observation& o) const override {
    const MotionCommand& c = o.agent->command();
    const bool moving = c.velocity.norm() > 1e-9 || std::abs(c.turnRate) > 1e-9;
    switch (kind_) {
      case Kind::None: return c.body == MotionCommand::Body::None;
      case Kind::Stand: return c.body == MotionCommand::Body::Velocity && !moving;
      case Kind::Walk:
        return (c.body == MotionCommand::Body::Velocity && moving) ||
               c.body == MotionCommand::Body::WalkTo;
      case Kind::WalkTo: return c.body == MotionCommand::Body::WalkTo;
      case Kind::Kick: return c.body == MotionCommand::Body::Kick;
      case Kind::Special: return c.body == MotionCommand::Body::Special;
    }
    return false;
  }
  std::string expected() const override { return "motion " + name_; }
  std::string actual(const Observation& o) const override {
    return describeCommand(o.agent->command());
  }

 private:
  Kind kind_;
  std::string name_;
};

// --- kick: {direction, tolerance_deg, min_strength} ------------------------------------------

class KickProbe final : public Probe {
 public:
  enum class Target { Goal, OwnGoal, Angle };
  KickProbe(Target t, double angle, double tolerance, double minStrength)
      : target_(t), angle_(angle), tolerance_(tolerance), minStrength_(minStrength) {}
  double wanted(const Observation& o) const {
    if (target_ == Target::Angle) return angle_;
    const WorldModel& w = *o.world;
    const Vec2 from = w.ballAge < 1e8 ? w.ballField : w.self.position();
    const Vec2 goal = target_ == Target::Goal ? w.opponentGoal() : w.ownGoal();
    return std::atan2(goal.y() - from.y(), goal.x() - from.x());
  }
  bool holds(const Observation& o) const override {
    const MotionCommand& c = o.agent->command();
    if (c.body != MotionCommand::Body::Kick || c.kickStrength < minStrength_) return false;
    const double diff = std::remainder(c.kickDirection - wanted(o), 2 * M_PI);
    return std::abs(diff) <= tolerance_ * M_PI / 180 + 1e-9;
  }
  std::string expected() const override {
    std::string where = target_ == Target::Goal      ? "the opponent goal"
                        : target_ == Target::OwnGoal ? "the own goal"
                                                     : shortNumber(angle_ * 180 / M_PI) + "°";
    return "kick toward " + where + " ±" + shortNumber(tolerance_) + "°" +
           (minStrength_ > 0 ? " at strength >= " + shortNumber(minStrength_) : "");
  }
  std::string actual(const Observation& o) const override {
    std::string s = describeCommand(o.agent->command());
    if (target_ != Target::Angle)
      s += " (goal direction " + shortNumber(wanted(o) * 180 / M_PI) + "°)";
    return s;
  }

 private:
  Target target_;
  double angle_, tolerance_, minStrength_;
};

}  // namespace

std::unique_ptr<Probe> parseMotionProbe(const std::string& key, const YAML::Node& v,
                                        const std::string& file, Diagnostics& diag) {
  const SourceLocation where = at(file, v);
  if (key == "motion") {
    auto t = text(v, file, key, diag);
    if (!t) return nullptr;
    const auto& names = MotionProbe::names();
    auto it = std::find(names.begin(), names.end(), *t);
    if (it == names.end()) {
      diag.error(where, "unknown motion '" + *t + "'", didYouMean(*t, names));
      return nullptr;
    }
    return std::make_unique<MotionProbe>(static_cast<MotionProbe::Kind>(it - names.begin()), *t);
  }
  if (key == "kick") {
    if (v.IsNull()) return std::make_unique<KickProbe>(KickProbe::Target::Goal, 0, 180, 0);
    if (!v.IsMap() ||
        !checkKeys(v, {"direction", "tolerance_deg", "min_strength"}, file, "kick", diag)) {
      if (!v.IsMap())
        diag.error(where,
                   "kick is a map {direction: goal | own_goal | DEGREES, tolerance_deg: 10}");
      return nullptr;
    }
    KickProbe::Target target = KickProbe::Target::Goal;
    double angle = 0, tol = 10, strength = 0;
    if (v["direction"]) {
      const std::string d = v["direction"].Scalar();
      if (d == "goal")
        target = KickProbe::Target::Goal;
      else if (d == "own_goal")
        target = KickProbe::Target::OwnGoal;
      else if (auto a =
                   number(v["direction"], file, "kick direction (goal, own_goal or degrees)", diag))
        target = KickProbe::Target::Angle, angle = *a * M_PI / 180;
      else
        return nullptr;
    }
    if (v["tolerance_deg"]) {
      auto t = number(v["tolerance_deg"], file, "tolerance_deg", diag);
      if (!t) return nullptr;
      tol = *t;
    }
    if (v["min_strength"]) {
      auto s = number(v["min_strength"], file, "min_strength", diag);
      if (!s) return nullptr;
      strength = *s;
    }
    return std::make_unique<KickProbe>(target, angle, tol, strength);
  }
  return nullptr;
}

}  // namespace libero::testing
