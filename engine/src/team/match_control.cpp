// The control channel's commands (docs/team.md, "Control channel").
#include <libero/control.hpp>

#include "params/tactics_data.hpp"

#include <sstream>

namespace libero {

namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool integer(const std::string& s, long& out) {
  try {
    std::size_t used = 0;
    out = std::stol(s, &used);
    return used == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

const char* kUsage =
    "commands: role TEAM NUMBER ROLE | param TEAM NUMBER NAME VALUE | pause | step [N] | resume | "
    "reload | status";

}  // namespace

TeamRuntime* MatchControl::team(const std::string& word, std::string& error) {
  long side = -1;
  if (!integer(word, side)) {
    error = "error team must be a number, got '" + word + "'";
    return nullptr;
  }
  for (TeamRuntime* t : match_.teams())
    if (t->side() == side) return t;
  error = "error no team " + word;
  return nullptr;
}

bool MatchControl::runCycle() {
  if (!paused_) return ++cycles_, true;
  if (steps_ > 0) {
    --steps_;
    ++cycles_;
    return true;
  }
  return false;
}

std::string MatchControl::execute(const std::string& line) {
  const auto w = words(line);
  if (w.empty()) return std::string("error empty command; ") + kUsage;
  const std::string& cmd = w[0];
  std::string error;
  if (cmd == "pause" && w.size() == 1) {
    paused_ = true;
    steps_ = 0;
    return "ok paused";
  }
  if (cmd == "resume" && w.size() == 1) {
    paused_ = false;
    steps_ = 0;
    return "ok running";
  }
  if (cmd == "step" && w.size() <= 2) {
    long n = 1;
    if (w.size() == 2 && (!integer(w[1], n) || n < 1))
      return "error step expects a count >= 1, got '" + w[1] + "'";
    paused_ = true;
    steps_ += n;
    return "ok stepping " + std::to_string(steps_);
  }
  if (cmd == "status" && w.size() == 1) {
    std::ostringstream out;
    out << "ok "
        << (!paused_     ? "running"
            : steps_ > 0 ? "stepping " + std::to_string(steps_) + " left,"
                         : std::string("paused"))
        << " time " << match_.platform().time() << " cycles " << cycles_;
    for (TeamRuntime* t : match_.teams())
      for (auto& r : t->robots()) out << " " << t->side() << ":" << r.number << "=" << r.role;
    return out.str();
  }
  if (cmd == "reload" && w.size() == 1) {
    if (!reload) return "error reload is not available in this run";
    std::string message;
    bool ok = reload(message);
    return (ok ? "ok " : "error ") + message;
  }
  if (cmd == "role" && w.size() == 4) {
    TeamRuntime* t = team(w[1], error);
    if (!t) return error;
    long number = 0;
    if (!integer(w[2], number) || !t->robot(static_cast<int>(number)))
      return "error team " + w[1] + " has no robot " + w[2];
    if (!t->requestRole(static_cast<int>(number), w[3])) {
      std::vector<std::string> known;
      for (const auto& [key, r] : t->def().roles) known.push_back(key);
      std::string hint = didYouMean(w[3], known);
      return "error unknown role '" + w[3] + "'" + (hint.empty() ? "" : " (" + hint + ")");
    }
    return "ok robot " + w[1] + ":" + w[2] + " plays " + w[3] + " from the next tick";
  }
  if (cmd == "param" && w.size() == 5) {
    TeamRuntime* t = team(w[1], error);
    if (!t) return error;
    long number = 0;
    TeamRobot* r = integer(w[2], number) ? t->robot(static_cast<int>(number)) : nullptr;
    if (!r) return "error team " + w[1] + " has no robot " + w[2];
    ParamId id = t->params().find(w[3]);
    if (id == kNoParam) return "error unknown parameter '" + w[3] + "'";
    const ParamSpec& spec = t->params().spec(id);
    auto v = parseLiteral(spec.type, w[4]);
    if (!v)
      return "error parameter '" + w[3] + "' expects a " + std::string(toString(spec.type)) +
             ", got '" + w[4] + "'";
    if (!inRange(spec, *v))  // as every other layer checks it: NaN is in no range
      return "error parameter '" + w[3] + "' must be in [" + formatValue(spec.min) + ", " +
             formatValue(spec.max) + "]";
    r->agent->setOverride(id, *v);
    return "ok " + w[3] + " = " + formatValue(*v) + " for robot " + w[1] + ":" + w[2];
  }
  return "error bad command '" + line + "'; " + kUsage;
}

}  // namespace libero
