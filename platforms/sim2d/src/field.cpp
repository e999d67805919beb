#include <sim2d/field.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libero::sim2d {

FieldGeometry::FieldGeometry(const FieldConfig& c) : c_(c) {
  // The goal width is the inner distance, so the post centres sit one radius further out.
  const double py = c.goalWidth / 2 + c.goalPostRadius;
  const double hx = c.length / 2;
  posts_ = {Vec2{hx, -py}, Vec2{hx, py}, Vec2{-hx, -py}, Vec2{-hx, py}};
}

bool FieldGeometry::inside(const Vec2& p, double margin) const {
  return std::abs(p.x()) <= halfLength() + margin && std::abs(p.y()) <= halfWidth() + margin;
}

Vec2 FieldGeometry::clampToCarpet(const Vec2& p, double radius) const {
  const double hx = halfLength() + c_.border - radius;
  const double hy = halfWidth() + c_.border - radius;
  return {std::clamp(p.x(), -hx, hx), std::clamp(p.y(), -hy, hy)};
}

bool FieldGeometry::inOwnPenaltyArea(int team, const Vec2& p) const {
  const double xFromOwnLine = halfLength() + attackSign(team) * p.x();  // 0 at the own line
  return xFromOwnLine >= 0 && xFromOwnLine <= c_.penaltyAreaLength &&
         std::abs(p.y()) <= c_.penaltyAreaWidth / 2;
}

double wrapAngle(double a) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;  // the common case, exact
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a <= 0) a += kTwoPi;
  return a - std::numbers::pi;
}

const char* toString(GameState s) {
  switch (s) {
    case GameState::Initial: return "initial";
    case GameState::Ready: return "ready";
    case GameState::Set: return "set";
    case GameState::Playing: return "playing";
    case GameState::Finished: return "finished";
  }
  return "?";
}

}  // namespace libero::sim2d
