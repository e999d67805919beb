#include "team/assignment/options.hpp"

#include <libero/assignment.hpp>

#include <cmath>

namespace libero {

namespace {
std::map<std::string, AssignmentFactory>& factories() {
  static std::map<std::string, AssignmentFactory> f;
  return f;
}
}  // namespace

AssignmentRegistration::AssignmentRegistration(const std::string& name, AssignmentFactory factory) {
  factories()[name] = std::move(factory);
}

std::vector<std::string> assignmentRuleNames() {
  std::vector<std::string> out;
  for (const auto& [name, f] : factories()) out.push_back(name);
  return out;
}

std::unique_ptr<AssignmentRule> makeAssignmentRule(const TeamDef& team, int number,
                                                   Diagnostics& diag) {
  auto it = factories().find(team.assignment);
  if (it == factories().end()) {
    diag.error(team.assignmentWhere, "unknown assignment rule '" + team.assignment + "'",
               didYouMean(team.assignment, assignmentRuleNames()));
    return nullptr;
  }
  return it->second(team, number, diag);
}

std::vector<std::string> roleNames(const TeamDef& team) {
  std::vector<std::string> out;
  for (const auto& [key, role] : team.roles) out.push_back(key);
  return out;
}

std::uint8_t roleId(const TeamDef& team, const std::string& role) {
  std::uint8_t i = 0;
  for (const auto& [key, r] : team.roles) {
    if (key == role) return i;
    ++i;
  }
  return kNoRole;
}

double estimateTimeToBall(const Pose2& pose, const Vec2& ball, double walkSpeed, double turnSpeed) {
  const Vec2 d = ball - pose.position();
  const double turn = std::abs(std::remainder(std::atan2(d.y(), d.x()) - pose.theta, 2 * M_PI));
  return d.norm() / walkSpeed + turn / turnSpeed;
}

double estimateTimeToBall(const WorldModel& w, double walkSpeed, double turnSpeed) {
  if (w.penalized || w.ballAge > 3.0) return 1e9;
  return estimateTimeToBall(w.self, w.ballField, walkSpeed, turnSpeed) + (w.fallen ? 5.0 : 0.0);
}

namespace assignment {

Options::Options(const TeamDef& team, Diagnostics& diag, std::vector<std::string> known)
    : team_(team), diag_(diag), known_(std::move(known)) {
  known_.push_back("silent_timeout");
  for (const auto& [key, value] : team.assignmentOptions) {
    bool ok = false;
    for (const auto& k : known_)
      ok = ok || k == key || (k.back() == '*' && key.rfind(k.substr(0, k.size() - 1), 0) == 0);
    if (!ok)
      diag.error(team.assignmentWhere,
                 "unknown option '" + key + "' of assignment rule '" + team.assignment + "'",
                 didYouMean(key, known_));
  }
}

double Options::number(const std::string& key, double fallback) {
  auto it = team_.assignmentOptions.find(key);
  if (it == team_.assignmentOptions.end()) return fallback;
  try {
    std::size_t used = 0;
    double v = std::stod(it->second, &used);
    if (used == it->second.size()) return v;
  } catch (const std::exception&) {
  }
  diag_.error(team_.assignmentWhere,
              "assignment option '" + key + "' expects a number, got '" + it->second + "'");
  return fallback;
}

std::string Options::role(const std::string& key, const std::string& fallback) {
  auto it = team_.assignmentOptions.find(key);
  std::string r = it == team_.assignmentOptions.end() ? fallback : it->second;
  if (!team_.roles.count(r))
    diag_.error(team_.assignmentWhere,
                "assignment rule '" + team_.assignment + "' needs role '" + r + "' (option '" +
                    key + "') but the team file has no such role",
                didYouMean(r, roleNames(team_)));
  return r;
}

bool Options::area(const std::string& key, Area& out) {
  auto it = team_.assignmentOptions.find(key);
  if (it == team_.assignmentOptions.end()) return false;
  double v[4];
  const char* p = it->second.c_str();
  for (double& x : v) {
    char* end = nullptr;
    x = std::strtod(p, &end);
    if (end == p) {
      diag_.error(team_.assignmentWhere, "assignment option '" + key +
                                             "' expects 'x0 y0 x1 y1', got '" + it->second + "'");
      return false;
    }
    p = end;
  }
  out = {std::min(v[0], v[2]), std::min(v[1], v[3]), std::max(v[0], v[2]), std::max(v[1], v[3])};
  return true;
}

const std::string& Options::initialRole(int number) const {
  static const std::string none;
  for (const auto& r : team_.robots)
    if (r.number == number) return r.role;
  return none;
}

}  // namespace assignment

}  // namespace libero
