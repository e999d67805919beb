#include "match_stats.hpp"

#include <cmath>
#include <cstdio>

namespace libero::cli {

namespace {
constexpr double kPossessionRadius = 0.5;  // a robot this close to the ball has it
}

std::string highLevelState(const Behavior& root) {
  const Behavior* b = &root;
  int depth = 0;
  std::string atDepth2;
  while (b) {
    // The root too: a role whose main behaviour is a state machine or an arbitrator.
    std::string d = b->detail();
    if (!d.empty()) return d;
    if (depth == 2) atDepth2 = b->info().name();
    const Behavior* next = nullptr;
    for (const auto& c : b->children())
      if (c->status() == Status::Running) {
        next = c.get();
        break;
      }
    b = next;
    ++depth;
  }
  return atDepth2.empty() ? "-" : atDepth2;
}

std::string activeSkill(const Behavior& root) {
  const Behavior* b = &root;
  std::string name = "-";
  while (b) {
    const Behavior* next = nullptr;
    for (const auto& c : b->children())
      if (c->status() == Status::Running) next = c.get();
    if (!next && b->status() == Status::Running) name = b->info().name();
    b = next;
  }
  return name;
}

void MatchStats::observe(const FieldView& v, double dt) {
  if (v.gameState == GameState::Playing) {
    // Possession: the team of the robot nearest the ball, if it is near enough.
    double best = kPossessionRadius;
    int team = -1, number = 0;
    for (const auto& r : v.robots) {
      if (r.penalized || r.fallen) continue;
      double d = (r.pose.position() - v.ball).norm();
      if (d < best) best = d, team = r.team, number = r.number;
    }
    if (team >= 0) {
      teams_[team].possession += dt;
      // A pass: the ball kicked by one robot reaches a teammate first.
      if (kickPending_ && number != lastKickNumber_) {
        if (team == lastKickTeam_) ++teams_[team].passes;
        kickPending_ = false;
      }
    }
  }
  for (const auto& e : v.events) {
    Team& t = teams_[e.team & 1];
    switch (e.kind) {
      case FieldView::Event::Kind::Goal:
        ++t.goals;
        kickPending_ = false;
        break;
      case FieldView::Event::Kind::Fall: ++t.falls; break;
      case FieldView::Event::Kind::Penalty: ++t.penalties; break;
      case FieldView::Event::Kind::BallOut: kickPending_ = false; break;
      case FieldView::Event::Kind::Kick: {
        ++t.kicks;
        lastKickTeam_ = e.team;
        lastKickNumber_ = e.number;
        kickPending_ = true;
        // A shot: the ball now heads for the opponent goal mouth.
        double goalX = e.team == 0 ? v.fieldLength / 2 : -v.fieldLength / 2;
        if (std::abs(v.ballVelocity.x()) > 1e-6 && (goalX - v.ball.x()) * v.ballVelocity.x() > 0) {
          double tHit = (goalX - v.ball.x()) / v.ballVelocity.x();
          double yHit = v.ball.y() + v.ballVelocity.y() * tHit;
          if (std::abs(yHit) < v.goalWidth / 2 + 0.2 && std::abs(goalX - v.ball.x()) < 4.5)
            ++t.shots;
        }
        break;
      }
    }
  }
  lastTime_ = v.time;
}

void MatchStats::roleTime(int team, const std::string& role, const std::string& state, double dt) {
  roleStates_[team & 1][role][state] += dt;
}

std::string MatchStats::report(const std::string& n0, const std::string& n1) const {
  std::string out;
  char line[256];
  const double total = teams_[0].possession + teams_[1].possession;
  std::snprintf(line, sizeof line, "%-22s %12s %12s\n", "", n0.c_str(), n1.c_str());
  out += line;
  auto row = [&](const char* name, double a, double b, const char* fmt) {
    char va[32], vb[32];
    std::snprintf(va, sizeof va, fmt, a);
    std::snprintf(vb, sizeof vb, fmt, b);
    std::snprintf(line, sizeof line, "%-22s %12s %12s\n", name, va, vb);
    out += line;
  };
  row("goals", teams_[0].goals, teams_[1].goals, "%.0f");
  row("possession %", total > 0 ? 100 * teams_[0].possession / total : 0,
      total > 0 ? 100 * teams_[1].possession / total : 0, "%.0f");
  row("shots", teams_[0].shots, teams_[1].shots, "%.0f");
  row("kicks", teams_[0].kicks, teams_[1].kicks, "%.0f");
  row("passes", teams_[0].passes, teams_[1].passes, "%.0f");
  row("falls", teams_[0].falls, teams_[1].falls, "%.0f");
  row("penalties", teams_[0].penalties, teams_[1].penalties, "%.0f");
  for (int side = 0; side < 2; ++side) {
    out += "\ntime per role and state, " + (side == 0 ? n0 : n1) + " (s):\n";
    for (const auto& [role, states] : roleStates_[side]) {
      out += "  " + role + ":";
      for (const auto& [state, secs] : states) {
        std::snprintf(line, sizeof line, "  %s %.0f", state.c_str(), secs);
        out += line;
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace libero::cli
