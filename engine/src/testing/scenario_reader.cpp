// Reads a scenario file's top level: what runs and the run's settings; the world, mocks and
// expectations are read by scenario_read_*.cpp (names are resolved in scenario_build.cpp).
#include "testing/scenario_read.hpp"
#include "testing/yaml_util.hpp"

#include <filesystem>
#include <optional>

namespace libero::testing {

namespace {

namespace fs = std::filesystem;

std::string resolvePath(const std::string& scenarioFile, const std::string& p) {
  if (fs::path(p).is_absolute()) return p;
  return (fs::path(scenarioFile).parent_path() / p).lexically_normal().string();
}

// The file a key of the scenario names, resolved against the scenario's folder; a missing one is
// reported where the scenario names it (a load error later would know only the path).
std::optional<std::string> existingFile(const YAML::Node& n, const std::string& file,
                                        const std::string& key, Diagnostics& diag) {
  const auto t = text(n, file, key, diag);
  if (!t) return std::nullopt;
  std::string path = resolvePath(file, *t);
  if (!fs::exists(path)) {
    diag.error(at(file, n), key + " file '" + *t + "' does not exist",
               "paths are relative to the scenario's folder: " + path);
    return std::nullopt;
  }
  return path;
}

void readRunSection(const YAML::Node& n, const std::string& file, ScenarioData& d,
                    Diagnostics& diag) {
  if (!n.IsMap()) {
    diag.error(at(file, n), "run is a map: {role: FILE} or {behavior: FILE, main: ID}");
    return;
  }
  if (!checkKeys(n, {"role", "behavior", "main", "tactics"}, file, "run", diag)) return;
  if (n["role"] && n["behavior"])
    diag.error(at(file, n["behavior"]), "run names either a role or a behavior, not both");
  if (!n["role"] && !n["behavior"]) diag.error(at(file, n), "run needs a role or a behavior");
  if (n["role"]) {
    if (auto r = existingFile(n["role"], file, "role", diag)) d.rolePath = *r, d.hasRole = true;
    d.nameWhere = at(file, n["role"]);
  }
  if (n["behavior"]) {
    const YAML::Node b = n["behavior"];
    if (b.IsSequence()) {
      for (const auto& e : b)
        if (auto t = existingFile(e, file, "behavior", diag)) d.behaviorFiles.push_back(*t);
    } else if (auto t = existingFile(b, file, "behavior", diag)) {
      d.behaviorFiles.push_back(*t);
    }
  }
  if (n["main"]) {
    if (auto m = text(n["main"], file, "main", diag)) {
      d.main = *m;
      d.mainWhere = at(file, n["main"]);
    }
  }
  if (n["tactics"]) {
    if (auto t = existingFile(n["tactics"], file, "tactics", diag)) d.tacticsPath = *t;
  }
}

void readRun(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag) {
  const std::size_t before = diag.size();
  readRunSection(n, file, d, diag);
  d.runKnown = diag.size() == before && (d.hasRole || !d.behaviorFiles.empty());
}

}  // namespace

bool readScenario(const std::string& source, const std::string& path, ScenarioData& d,
                  Diagnostics& diag) {
  const std::size_t before = diag.size();
  d.file = path;
  YAML::Node root;
  try {
    root = YAML::Load(source);
  } catch (const YAML::Exception& e) {
    diag.error({path, e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + e.msg);
    return false;
  }
  if (!root.IsMap()) {
    diag.error(at(path, root), "a scenario file is a map starting with 'scenario: NAME'");
    return false;
  }
  static const std::vector<std::string> keys{"scenario", "run",   "params",  "flags",  "seed",
                                             "rate",     "world", "physics", "script", "mocks",
                                             "duration", "ticks", "expect"};
  // An unknown key leaves every section as written: what is read can still be built, so the
  // names it uses are checked too and a typo in a key hides none of the scenario's errors.
  checkKeys(root, keys, path, "a scenario", diag);
  const std::size_t unknownKeys = diag.size() - before;
  if (!root["scenario"])
    diag.error({path, 1, 1}, "missing 'scenario: NAME'");
  else if (auto n = text(root["scenario"], path, "scenario", diag))
    d.name = *n;
  if (!root["run"])
    diag.error({path, 1, 1}, "missing 'run: {role: FILE}' or 'run: {behavior: FILE}'");
  else
    readRun(root["run"], path, d, diag);
  if (const auto p = root["params"]) {
    if (!p.IsMap())
      diag.error(at(path, p), "params maps parameter names to values");
    else
      for (const auto& kv : p) {
        auto t = literalText(kv.second);
        if (!t)
          diag.error(at(path, kv.second), "a parameter value is a scalar");
        else
          d.params[kv.first.Scalar()] = {*t, at(path, kv.first)};
      }
  }
  if (const auto f = root["flags"]) {
    if (!f.IsMap())
      diag.error(at(path, f), "flags maps director flag names to true or false");
    else
      for (const auto& kv : f)
        if (auto b = boolean(kv.second, path, "flag " + kv.first.Scalar(), diag))
          d.flags[kv.first.Scalar()] = {*b, at(path, kv.first)};
  }
  if (root["seed"]) {
    auto s = number(root["seed"], path, "seed", diag);
    if (s && *s >= 0)
      d.seed = static_cast<std::uint64_t>(*s);
    else if (s)
      diag.error(at(path, root["seed"]), "seed must not be negative");
  }
  if (root["rate"]) {
    auto r = number(root["rate"], path, "rate", diag);
    if (r && (*r <= 0 || *r > 1000))
      diag.error(at(path, root["rate"]), "rate is ticks per second, 1..1000");
    else if (r)
      d.rate = *r;
  }
  if (root["world"]) readWorld(root["world"], path, d, diag);
  if (root["physics"]) {
    d.physicsWhere = at(path, root["physics"]);
    if (auto p = text(root["physics"], path, "physics", diag)) d.physics = *p == "none" ? "" : *p;
  }
  if (root["script"]) readScript(root["script"], path, d, diag);
  if (root["mocks"]) readMocks(root["mocks"], path, d, diag);
  double duration = 10;
  if (root["duration"] && root["ticks"])
    diag.error(at(path, root["ticks"]), "give either duration (seconds) or ticks");
  if (root["duration"]) {
    auto v = number(root["duration"], path, "duration", diag);
    if (v && *v <= 0)
      diag.error(at(path, root["duration"]), "duration must be positive");
    else if (v)
      duration = *v;
  }
  d.ticks = static_cast<int>(std::lround(duration * d.rate));
  if (root["ticks"]) {
    auto v = number(root["ticks"], path, "ticks", diag);
    if (v && *v < 1)
      diag.error(at(path, root["ticks"]), "ticks must be at least 1");
    else if (v)
      d.ticks = static_cast<int>(*v);
  }
  if (!root["expect"])
    diag.error({path, 1, 1}, "missing 'expect:' (a scenario without expectations tests nothing)");
  else
    readExpectations(root["expect"], path, d, diag);
  if (!d.physics.empty() && root["rate"])
    diag.error(at(path, root["rate"]),
               "a physics runs at its own rate; rate is for the scripted world");
  if (!d.physics.empty() && !d.script.empty())
    diag.error(at(path, root["script"]),
               "a scenario has either scripted changes or physics, not both");
  return diag.size() == before + unknownKeys;
}

}  // namespace libero::testing
