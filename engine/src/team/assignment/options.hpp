#pragma once
// Reading an assignment rule's options from the team file, with errors at the `assignment`
// location of the team file.
#include <libero/assignment.hpp>

namespace libero::assignment {

struct Area {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(const Vec2& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
  Vec2 centre() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
};

class Options {
 public:
  // `known`: the option names of the rule ("zone.*" matches a prefix); others are errors.
  Options(const TeamDef& team, Diagnostics& diag, std::vector<std::string> known);
  double number(const std::string& key, double fallback);
  // A role key the rule uses; an error when the team file has no such role.
  std::string role(const std::string& key, const std::string& fallback);
  bool area(const std::string& key, Area& out);
  const std::string& initialRole(int number) const;

 private:
  const TeamDef& team_;
  Diagnostics& diag_;
  std::vector<std::string> known_;
};

// The best ball estimate a robot has: its own when recent, else the freshest team ball.
inline bool bestBall(const WorldModel& w, Vec2& out) {
  if (w.ballAge < 1.0) {
    out = w.ballField;
    return true;
  }
  double best = 1e9;
  for (const auto& b : w.teamBalls)
    if (b.age < best) {
      best = b.age;
      out = b.ball;
    }
  if (best < 3.0) return true;
  if (w.ballAge < 3.0) {
    out = w.ballField;
    return true;
  }
  return false;
}

}  // namespace libero::assignment
