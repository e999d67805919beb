// Reading SimConfig from YAML. Every key is declared once with its target and range, so the
// list of accepted keys, the range checks and the unknown-key check cannot drift apart.
#include <sim2d/config.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace libero::sim2d {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// yaml-cpp marks are 0-based; people count from 1.
std::string at(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return "";
  return " (line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1) + ")";
}

[[noreturn]] void fail(const std::string& key, const YAML::Node& n, const std::string& what) {
  throw std::runtime_error("sim2d config: " + key + ": " + what + at(n));
}

double readNumber(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(key, n, "expected a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, n, "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(key, n, "expected a finite number");
  return v;
}

Pose2 readPose(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 3) fail(key, n, "expected [x, y, theta]");
  return {readNumber(n[0], key + "[0]"), readNumber(n[1], key + "[1]"),
          readNumber(n[2], key + "[2]")};
}

// One YAML map whose keys are declared with their targets; finish() rejects the others.
class Section {
 public:
  Section(const YAML::Node& node, std::string prefix) : node_(node), prefix_(std::move(prefix)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(prefix_, node_, "expected a map");
  }

  using Reader = std::function<void(const YAML::Node&, const std::string& key)>;
  Section& custom(const char* name, const Reader& read) {
    known_.emplace_back(name);
    if (node_ && node_.IsMap()) {
      const YAML::Node v = node_[name];
      if (v) read(v, key(name));
    }
    return *this;
  }
  Section& num(const char* name, double& target, double min, double max, bool openMin = false) {
    return custom(name, [&target, min, max, openMin](const YAML::Node& v, const std::string& k) {
      const double x = readNumber(v, k);
      if (x < min || x > max || (openMin && x == min)) {
        fail(k, v,
             "value " + v.Scalar() + " out of range " + (openMin ? "(" : "[") + fmt(min) + ", " +
                 fmt(max) + "]");
      }
      target = x;
    });
  }
  Section& positive(const char* name, double& t) { return num(name, t, 0, kInf, true); }
  Section& nonNegative(const char* name, double& t) { return num(name, t, 0, kInf); }
  Section& probability(const char* name, double& t) { return num(name, t, 0, 1); }
  Section& integer(const char* name, int& target, int min, int max) {
    return custom(name, [&target, min, max](const YAML::Node& v, const std::string& k) {
      const double x = readNumber(v, k);
      if (x != std::floor(x) || x < min || x > max) {
        fail(k, v,
             "expected a whole number in [" + std::to_string(min) + ", " + std::to_string(max) +
                 "], got " + v.Scalar());
      }
      target = static_cast<int>(x);
    });
  }
  Section& flag(const char* name, bool& target) {
    return custom(name, [&target](const YAML::Node& v, const std::string& k) {
      if (!v.IsScalar()) fail(k, v, "expected true or false");
      try {
        target = v.as<bool>();
      } catch (const YAML::Exception&) {
        fail(k, v, "expected true or false, got '" + v.Scalar() + "'");
      }
    });
  }
  void finish() const {
    if (!node_ || !node_.IsMap()) return;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      bool ok = false;
      for (const auto& k : known_) ok = ok || k == name;
      if (!ok) fail(key(name), it->first, "unknown key");
    }
  }

 private:
  std::string key(const std::string& name) const {
    return prefix_.empty() ? name : prefix_ + "." + name;
  }
  static std::string fmt(double x) {
    if (std::isinf(x)) return "inf";
    std::string s = std::to_string(x);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  }
  YAML::Node node_;
  std::string prefix_;
  std::vector<std::string> known_;
};

}  // namespace

std::vector<Pose2> defaultKickoffPoses() {
  return {{-4.2, 0, 0},    {-1.0, 0, 0},   {-2.0, 1.2, 0}, {-2.0, -1.2, 0},
          {-3.2, -0.5, 0}, {-1.2, 2.2, 0}, {-1.2, -2.2, 0}};
}

SimConfig loadSimConfig(const YAML::Node& root) {
  SimConfig c;
  Section top(root, "");
  top.num("rate", c.rate, 1, 1000).custom("robots", [&](const YAML::Node& v, const std::string& k) {
    // One number for both teams, or [team0, team1].
    auto size = [&](const YAML::Node& n, const std::string& kk) {
      const double x = readNumber(n, kk);
      if (x != std::floor(x) || x < 1 || x > kMaxRobotsPerTeam) {
        fail(kk, n, "a team has 1 to " + std::to_string(kMaxRobotsPerTeam) + " robots");
      }
      return static_cast<int>(x);
    };
    if (v.IsSequence()) {
      if (v.size() != 2) fail(k, v, "expected one number or [team0, team1]");
      c.robots = {size(v[0], k + "[0]"), size(v[1], k + "[1]")};
    } else {
      c.robots[0] = c.robots[1] = size(v, k);
    }
  });

  FieldConfig& f = c.field;
  Section field(root["field"], "field");
  field.positive("length", f.length)
      .positive("width", f.width)
      .nonNegative("border", f.border)
      .positive("goal_width", f.goalWidth)
      .nonNegative("goal_depth", f.goalDepth)
      .positive("goal_post_radius", f.goalPostRadius)
      .positive("penalty_area_length", f.penaltyAreaLength)
      .positive("penalty_area_width", f.penaltyAreaWidth)
      .positive("goal_area_length", f.goalAreaLength)
      .positive("goal_area_width", f.goalAreaWidth)
      .positive("centre_circle_radius", f.centreCircleRadius)
      .positive("penalty_mark_distance", f.penaltyMarkDistance);

  RobotConfig& r = c.robot;
  Section robot(root["robot"], "robot");
  robot.positive("radius", r.radius)
      .positive("max_forward", r.maxForward)
      .positive("max_backward", r.maxBackward)
      .positive("max_side", r.maxSide)
      .positive("max_turn", r.maxTurn)
      .positive("accel", r.accel)
      .positive("turn_accel", r.turnAccel)
      .nonNegative("get_up_time", r.getUpTime)
      .nonNegative("fall_prob_per_speed", r.fallProbPerSpeed)
      .nonNegative("fall_speed_threshold", r.fallSpeedThreshold)
      .probability("fall_prob_max", r.fallProbMax)
      .num("head_max_yaw", r.headMaxYaw, 0, 3.1416)
      .positive("head_speed", r.headSpeed)
      .positive("walk_speed_gain", r.walkSpeedGain)
      .positive("walk_turn_gain", r.walkTurnGain)
      .positive("walk_omni_distance", r.walkOmniDistance)
      .nonNegative("block_reach", r.blockReach)
      .nonNegative("block_duration", r.blockDuration);

  BallConfig& b = c.ball;
  Section ball(root["ball"], "ball");
  ball.positive("radius", b.radius)
      .positive("deceleration", b.deceleration)
      .probability("post_restitution", b.postRestitution)
      .probability("robot_restitution", b.robotRestitution);

  KickConfig& k = c.kick;
  Section kick(root["kick"], "kick");
  kick.positive("max_speed", k.maxSpeed)
      .positive("reach", k.reach)
      .positive("half_width", k.halfWidth)
      .nonNegative("duration", k.duration)
      .nonNegative("direction_noise_base", k.directionNoiseBase)
      .nonNegative("direction_noise_per_rad", k.directionNoisePerRad)
      .nonNegative("speed_noise", k.speedNoise);

  PerceptionConfig& p = c.perception;
  Section perception(root["perception"], "perception");
  perception.flag("enabled", p.enabled)
      .num("fov_half_angle", p.fovHalfAngle, 0, 3.1416)
      .flag("occlusion", p.occlusion)
      .positive("ball_max_range", p.ballMaxRange)
      .positive("robot_max_range", p.robotMaxRange)
      .nonNegative("detect_full_range", p.detectFullRange)
      .probability("detect_prob_near", p.detectProbNear)
      .probability("detect_prob_far", p.detectProbFar)
      .nonNegative("noise_base", p.noiseBase)
      .nonNegative("noise_per_metre", p.noisePerMetre)
      .nonNegative("robot_heading_noise", p.robotHeadingNoise)
      .nonNegative("loc_std_xy", p.locStdXY)
      .nonNegative("loc_std_theta", p.locStdTheta)
      .positive("loc_correlation_time", p.locCorrelationTime)
      .flag("teammates_from_team", p.teammatesFromTeam);

  GameConfig& g = c.game;
  Section game(root["game"], "game");
  game.nonNegative("initial_duration", g.initialDuration)
      .nonNegative("ready_duration", g.readyDuration)
      .flag("ready_ends_when_positioned", g.readyEndsWhenPositioned)
      .nonNegative("ready_tolerance", g.readyTolerance)
      .nonNegative("set_duration", g.setDuration)
      .positive("half_duration", g.halfDuration)
      .nonNegative("penalty_duration", g.penaltyDuration)
      .flag("leaving_field_penalty", g.leavingFieldPenalty)
      .nonNegative("leaving_field_margin", g.leavingFieldMargin)
      .flag("start_in_kickoff_positions", g.startInKickoffPositions)
      .integer("first_kickoff_team", g.firstKickoffTeam, 0, 1)
      .custom("kickoff_poses",
              [&](const YAML::Node& v, const std::string& key) {
                if (!v.IsSequence() || v.size() == 0)
                  fail(key, v, "expected a list of [x, y, theta]");
                g.kickoffPoses.clear();
                for (std::size_t i = 0; i < v.size(); ++i) {
                  g.kickoffPoses.push_back(readPose(v[i], key + "[" + std::to_string(i) + "]"));
                }
              })
      .custom("kickoff_striker", [&](const YAML::Node& v, const std::string& key) {
        g.kickoffStriker = readPose(v, key);
      });

  TeamChannelConfig& t = c.teamChannel;
  Section channel(root["team_channel"], "team_channel");
  channel.nonNegative("delay", t.delay)
      .probability("loss", t.loss)
      .integer("max_bytes", t.maxBytes, 0, 1 << 20);

  top.custom("field", [](const YAML::Node&, const std::string&) {})
      .custom("robot", [](const YAML::Node&, const std::string&) {})
      .custom("ball", [](const YAML::Node&, const std::string&) {})
      .custom("kick", [](const YAML::Node&, const std::string&) {})
      .custom("perception", [](const YAML::Node&, const std::string&) {})
      .custom("game", [](const YAML::Node&, const std::string&) {})
      .custom("team_channel", [](const YAML::Node&, const std::string&) {});
  for (const Section* s : {&top, &field, &robot, &ball, &kick, &perception, &game, &channel}) {
    s->finish();
  }
  validate(c);
  return c;
}

SimConfig loadSimConfigFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("sim2d config: " + path + ": " + e.what());
  }
  try {
    return loadSimConfig(root);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void validate(const SimConfig& c) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string("sim2d config: ") + what);
  };
  require(c.rate > 0, "rate must be positive");
  for (int n : c.robots) require(n >= 1 && n <= kMaxRobotsPerTeam, "robots: 1 to 7 per team");
  require(c.field.length > 0 && c.field.width > 0, "field.length and field.width must be positive");
  require(c.field.goalWidth + 2 * c.field.goalPostRadius < c.field.width,
          "field.goal_width must be smaller than field.width");
  require(c.ball.deceleration > 0, "ball.deceleration must be positive");
  require(c.perception.detectFullRange < c.perception.ballMaxRange &&
              c.perception.detectFullRange < c.perception.robotMaxRange,
          "perception.detect_full_range must be below the maximum ranges");
  require(c.perception.locCorrelationTime > 0, "perception.loc_correlation_time must be positive");
  require(c.game.firstKickoffTeam == 0 || c.game.firstKickoffTeam == 1,
          "game.first_kickoff_team must be 0 or 1");
  require(c.teamChannel.loss >= 0 && c.teamChannel.loss <= 1,
          "team_channel.loss must be in [0, 1]");
}

}  // namespace libero::sim2d
