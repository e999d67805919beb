#include <libero/assignment.hpp>
#include <libero/roles.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace libero {

namespace fs = std::filesystem;

namespace {

SourceLocation at(const std::string& path, const YAML::Node& n) {
  return {path, n.Mark().line + 1, n.Mark().column + 1};
}

// Whether `path` names a file, without throwing (a name too long for the file system throws
// from the plain overload).
bool isFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool loadYaml(const std::string& path, YAML::Node& out, Diagnostics& diag) {
  if (!isFile(path)) {
    diag.error({path, 0, 0}, "cannot open file (it does not exist or is not a regular file)");
    return false;
  }
  try {
    out = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    diag.error({path, 0, 0}, "cannot open file");
    return false;
  } catch (const YAML::Exception& e) {
    diag.error({path, e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + e.msg);
    return false;
  } catch (const std::exception& e) {  // reading failed (I/O)
    diag.error({path, 0, 0}, std::string("cannot read file: ") + e.what());
    return false;
  }
  if (!out.IsMap()) {
    diag.error(at(path, out), "expected a map of settings");
    return false;
  }
  return true;
}

std::string resolve(const std::string& base, const std::string& rel) {
  fs::path p = rel;
  if (p.is_relative()) p = fs::path(base).parent_path() / p;
  return p.lexically_normal().string();
}

bool scalar(const std::string& path, const YAML::Node& n, const std::string& key, std::string& out,
            Diagnostics& diag) {
  if (!n.IsScalar()) {
    diag.error(at(path, n), "'" + key + "' must be a single value");
    return false;
  }
  out = n.Scalar();
  return true;
}

// A map key's text; a key that is not a plain value (`? [a]`) is reported and read as "".
std::string keyOf(const std::string& path, const YAML::Node& k, Diagnostics& diag) {
  if (k.IsScalar()) return k.Scalar();
  diag.error(at(path, k), "a key must be a name, not a list or a map");
  return {};
}

}  // namespace

bool loadRole(const std::string& path, RoleDef& role, Diagnostics& diag) {
  const std::size_t before = diag.size();
  YAML::Node root;
  if (!loadYaml(path, root, diag)) return false;
  role.path = path;
  role.where = at(path, root);
  for (const auto& kv : root) {
    const std::string key = keyOf(path, kv.first, diag);
    if (key.empty()) continue;
    if (key == "role")
      scalar(path, kv.second, key, role.name, diag);
    else if (key == "main") {
      if (scalar(path, kv.second, key, role.main, diag)) role.mainWhere = at(path, kv.second);
    } else if (key == "behavior" || key == "behaviour") {
      std::string rel;
      if (scalar(path, kv.second, key, rel, diag)) {
        role.behavior = resolve(path, rel);
        if (!isFile(role.behavior))
          diag.error(
              at(path, kv.second),
              "behaviour file '" + rel + "' does not exist (looked for " + role.behavior + ")");
      }
    } else if (key == "params") {
      if (!kv.second.IsMap()) {
        diag.error(at(path, kv.second), "'params' maps parameter names to values");
        continue;
      }
      for (const auto& p : kv.second) {
        std::string value;
        const std::string name = keyOf(path, p.first, diag);
        if (!name.empty() && scalar(path, p.second, name, value, diag))
          role.params[name] = {value, at(path, p.second)};
      }
    } else {
      diag.error(at(path, kv.first), "unknown role setting '" + key + "'",
                 didYouMean(key, {"role", "behavior", "main", "params"}));
    }
  }
  if (role.behavior.empty() && diag.size() == before)
    diag.error(role.where, "a role needs 'behavior: FILE'");
  if (role.name.empty()) role.name = fs::path(path).stem().string();
  return diag.size() == before;
}

bool loadTeam(const std::string& path, TeamDef& team, Diagnostics& diag) {
  const std::size_t before = diag.size();
  YAML::Node root;
  if (!loadYaml(path, root, diag)) return false;
  team.path = path;
  const std::vector<std::string> rules = assignmentRuleNames();
  // Every role key the file names, also of roles whose file has errors: a robot playing one is
  // not reported again as playing an unknown role.
  std::set<std::string> declared;
  YAML::Node robots;
  for (const auto& kv : root) {
    const std::string key = keyOf(path, kv.first, diag);
    if (key.empty()) continue;
    if (key == "team")
      scalar(path, kv.second, key, team.name, diag);
    else if (key == "tactics") {
      std::string rel;
      if (scalar(path, kv.second, key, rel, diag)) team.tactics = resolve(path, rel);
    } else if (key == "assignment") {
      team.assignmentWhere = at(path, kv.second);
      if (kv.second.IsMap()) {
        for (const auto& o : kv.second) {
          const std::string k = keyOf(path, o.first, diag);
          if (k.empty()) continue;
          if (k == "rule")
            scalar(path, o.second, k, team.assignment, diag);
          else
            scalar(path, o.second, k, team.assignmentOptions[k], diag);
        }
      } else {
        scalar(path, kv.second, key, team.assignment, diag);
      }
      if (std::find(rules.begin(), rules.end(), team.assignment) == rules.end())
        diag.error(team.assignmentWhere, "unknown assignment rule '" + team.assignment + "'",
                   didYouMean(team.assignment, rules));
    } else if (key == "roles") {
      if (!kv.second.IsMap()) {
        diag.error(at(path, kv.second), "'roles' maps role names to role files");
        continue;
      }
      for (const auto& r : kv.second) {
        RoleDef role;
        std::string rel;
        const std::string key = keyOf(path, r.first, diag);
        if (key.empty()) continue;
        declared.insert(key);
        if (!scalar(path, r.second, key, rel, diag)) continue;
        std::string file = resolve(path, rel);
        if (!isFile(file)) {
          diag.error(at(path, r.second),
                     "role file '" + rel + "' does not exist (looked for " + file + ")");
          continue;
        }
        if (loadRole(file, role, diag)) team.roles[key] = std::move(role);
      }
    } else if (key == "robots") {
      robots = kv.second;
    } else {
      diag.error(at(path, kv.first), "unknown team setting '" + key + "'",
                 didYouMean(key, {"team", "roles", "tactics", "assignment", "robots"}));
    }
  }
  if (!robots || !robots.IsSequence() || robots.size() == 0 || robots.size() > 7) {
    diag.error(at(path, robots ? robots : root), "'robots' must list 1 to 7 robots");
  } else {
    std::set<int> numbers;
    for (const auto& r : robots) {
      TeamDef::Robot robot;
      robot.where = at(path, r);
      if (!r.IsMap() || !r["number"] || !r["role"]) {
        diag.error(robot.where, "a robot is {number: N, role: NAME}");
        continue;
      }
      robot.number = r["number"].as<int>(0);
      if (!scalar(path, r["role"], "role", robot.role, diag)) continue;
      if (robot.number < 1 || !numbers.insert(robot.number).second)
        diag.error(robot.where, "robot numbers must be distinct and start at 1");
      if (!declared.count(robot.role))
        diag.error(at(path, r["role"]), "unknown role '" + robot.role + "'",
                   didYouMean(robot.role, {declared.begin(), declared.end()}));
      team.robots.push_back(robot);
    }
  }
  if (team.name.empty()) team.name = fs::path(path).stem().string();
  // The rule's options are checked now, with the file's other errors (the team's build makes
  // the rule again for every robot).
  if (std::find(rules.begin(), rules.end(), team.assignment) != rules.end() && !team.robots.empty())
    makeAssignmentRule(team, team.robots.front().number, diag);
  return diag.size() == before;
}

}  // namespace libero
