// `zones`: each robot owns a chase area (options `zone.<number>.chase: "x0 y0 x1 y1"`). A robot
// chases (plays the `chaser` role) when the ball is in its chase area and no teammate whose
// chase area also holds the ball is faster (from messages; without messages the area alone
// decides). Otherwise it plays its `zone.<number>.role` (default: its role in the team file).
// `zone.<number>.position` (area) and `zone.<number>.home` ("x y") are read and checked for the
// positioning skills; the rule itself only uses the chase area.
#include "team/assignment/options.hpp"

#include <array>

namespace libero {
namespace {

class ZonesRule final : public AssignmentRule {
 public:
  ZonesRule(const TeamDef& team, int number, Diagnostics& diag) : number_(number) {
    assignment::Options o(team, diag, {"chaser", "zone.*"});
    chaser_ = o.role("chaser", "striker");
    for (const auto& r : team.robots) {
      if (r.number < 1 || r.number > 7) continue;
      const std::string p = "zone." + std::to_string(r.number) + ".";
      auto& z = zones_[static_cast<std::size_t>(r.number)];
      z.hasChase = o.area(p + "chase", z.chase);
      assignment::Area position;
      o.area(p + "position", position);
      auto home = team.assignmentOptions.find(p + "home");
      if (home != team.assignmentOptions.end()) {
        double x = 0, y = 0;
        if (std::sscanf(home->second.c_str(), "%lf %lf", &x, &y) != 2)
          diag.error(team.assignmentWhere,
                     "assignment option '" + p + "home' expects 'x y', got '" + home->second + "'");
      }
      z.role = team.assignmentOptions.count(p + "role") ? o.role(p + "role", "") : r.role;
    }
  }

  std::string decide(const AssignmentInput& in) override {
    const Zone& mine = zones_[static_cast<std::size_t>(number_)];
    Vec2 ball;
    if (!mine.hasChase || !assignment::bestBall(in.world, ball) || !mine.chase.contains(ball))
      return mine.role;
    for (const auto& r : in.world.teammates) {
      if (r.number < 1 || r.number > 7 || !in.inbox.fresh(r.number, in.world.time)) continue;
      const Zone& z = zones_[static_cast<std::size_t>(r.number)];
      const bool faster =
          r.timeToBall < in.timeToBall || (r.timeToBall == in.timeToBall && r.number < number_);
      if (z.hasChase && z.chase.contains(ball) && faster) return mine.role;
    }
    return chaser_;
  }

 private:
  struct Zone {
    bool hasChase = false;
    assignment::Area chase;
    std::string role;
  };
  int number_;
  std::string chaser_;
  std::array<Zone, 8> zones_{};
};

const AssignmentRegistration reg{"zones", [](const TeamDef& team, int number, Diagnostics& diag) {
                                   return std::make_unique<ZonesRule>(team, number, diag);
                                 }};

}  // namespace
}  // namespace libero
