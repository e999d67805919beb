#pragma once
// Small helpers shared by the positioning skills.
#include <libero/behavior.hpp>
#include <libero/registry.hpp>

#include <algorithm>
#include <cmath>

namespace libero::positioning {

// Skills need the world model; without one they fail with an error instead of guessing.
inline bool haveWorld(TickContext& ctx, const NodeInfo& node) {
  if (ctx.world) return true;
  reportError(ctx, &node,
              std::string(node.id()) + " needs the world model (TickContext::world is null)");
  return false;
}

// The heading from `from` toward `to` (radians, field frame); `fallback` when they coincide.
inline double headingTo(const Vec2& from, const Vec2& to, double fallback) {
  const Vec2 d = to - from;
  return d.squaredNorm() < 1e-12 ? fallback : std::atan2(d.y(), d.x());
}

// A pose at `p` facing `look`.
inline Pose2 poseFacing(const Vec2& p, const Vec2& look, double fallback) {
  return Pose2{p.x(), p.y(), headingTo(p, look, fallback)};
}

// Registration of each skill (one per file) and of the whole plugin.
void registerGoalkeeperPosition(Registry& r);
void registerDefenderPosition(Registry& r);
void registerUtilityPosition(Registry& r);
void registerSelectPassTarget(Registry& r);
void registerTeamBall(Registry& r);
void registerTimeToBall(Registry& r);
void registerPositioningSkills(Registry& r);

}  // namespace libero::positioning
