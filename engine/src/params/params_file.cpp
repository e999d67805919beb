// The tactics file: top level (params, director, tuners) and the `params:` section, which
// declares team-wide parameters the same way a skill's manifest does.
#include <libero/tactics.hpp>

#include "params/reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace libero {

std::string_view toString(MergeMode m) {
  switch (m) {
    case MergeMode::Override: return "override";
    case MergeMode::Min: return "min";
    case MergeMode::Max: return "max";
    case MergeMode::Sum: return "sum";
    case MergeMode::Blend: return "blend";
  }
  return "?";
}

namespace tactics_detail {

std::string scalarText(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : std::string(); }

bool Reader::onlyKeys(const YAML::Node& map, const std::vector<std::string>& known,
                      const char* what) const {
  bool ok = true;
  for (const auto& kv : map) {
    std::string key = scalarText(kv.first);
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    std::string hint = didYouMean(key, known);
    error(kv.first, "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")",
          hint);
    ok = false;
  }
  return ok;
}

ParamId Reader::param(const YAML::Node& key) const {
  std::string name = scalarText(key);
  ParamId id = params.find(name);
  if (id == kNoParam)
    error(key, "unknown parameter '" + name + "'",
          params.size()
              ? didYouMean(name, params.names())
              : "declare it in the file's params: section or load the skills that declare it");
  return id;
}

namespace {

// A literal of a parameter's type written in YAML: a scalar, or [x, y] / [x, y, theta].
std::optional<Value> literalOf(ValueType type, const YAML::Node& n) {
  if (n.IsSequence() && (type == ValueType::Vec2 || type == ValueType::Pose2)) {
    std::string text;
    for (std::size_t i = 0; i < n.size(); ++i) text += (i ? ";" : "") + scalarText(n[i]);
    return parseLiteral(type, text);
  }
  if (!n.IsScalar()) return std::nullopt;
  if (type == ValueType::Bool) {
    if (n.Scalar() == "true") return Value(true);
    if (n.Scalar() == "false") return Value(false);
    return std::nullopt;
  }
  return parseLiteral(type, n.Scalar());
}

double numberOr(const Reader& r, const YAML::Node& n, double fallback) {
  auto v = n.IsScalar() ? parseLiteral(ValueType::Double, n.Scalar()) : std::nullopt;
  if (!v) {
    r.error(n, "expected a number");
    return fallback;
  }
  return std::get<double>(*v);
}

void readParam(Reader& r, const YAML::Node& key, const YAML::Node& body) {
  ParamSpec spec;
  spec.name = scalarText(key);
  if (!body.IsMap()) {
    r.error(body,
            "parameter '" + spec.name +
                "' is declared as a map: {type: double, default: 0, min: .., max: .., unit: ..}");
    return;
  }
  if (!r.onlyKeys(body, {"type", "default", "min", "max", "unit", "description"},
                  "a parameter declaration"))
    return;
  if (const YAML::Node t = body["type"]) {
    auto type = valueTypeFromString(scalarText(t));
    if (!type || *type == ValueType::Any) {
      r.error(t, "unknown type '" + scalarText(t) + "'",
              "use bool, int, double, string, vec2 or pose2");
      return;
    }
    spec.type = *type;
  }
  if (const YAML::Node mn = body["min"]) spec.min = numberOr(r, mn, spec.min);
  if (const YAML::Node mx = body["max"]) spec.max = numberOr(r, mx, spec.max);
  if ((body["min"] || body["max"]) && !isNumeric(spec.type)) {
    r.error(body["min"] ? body["min"] : body["max"],
            "a " + std::string(toString(spec.type)) + " parameter has no range");
    return;
  }
  if (spec.min > spec.max) {
    r.error(body["min"], "min is greater than max for '" + spec.name + "'");
    return;
  }
  if (const YAML::Node u = body["unit"]) spec.unit = scalarText(u);
  if (const YAML::Node d = body["description"]) spec.description = scalarText(d);
  const YAML::Node def = body["default"];
  if (!def) {
    r.error(key, "parameter '" + spec.name + "' needs a default");
    return;
  }
  auto value = literalOf(spec.type, def);
  if (!value) {
    r.error(def, "'" + scalarText(def) + "' is not a " + std::string(toString(spec.type)) +
                     " (default of '" + spec.name + "')");
    return;
  }
  if (!inRange(spec, *value)) {
    r.error(def, "default " + formatValue(*value) + " of '" + spec.name +
                     "' is outside its range " + describeRange(spec));
    return;
  }
  spec.defaultValue = *value;
  if (ParamId existing = r.params.find(spec.name); existing != kNoParam) {
    const ParamSpec& old = r.params.spec(existing);
    // The table merges identical declarations only: a tactics file and a skill that disagree
    // on a parameter would silently change what the skill was tuned for.
    if (old.type != spec.type || old.defaultValue != spec.defaultValue || old.min != spec.min ||
        old.max != spec.max || old.unit != spec.unit) {
      r.error(key,
              "parameter '" + spec.name + "' is already declared as " +
                  std::string(toString(old.type)) + " default " + formatValue(old.defaultValue) +
                  " in " + describeRange(old) + "; this declaration differs",
              "declarations of one parameter must agree in type, default, range and unit");
    }
    return;
  }
  r.params.declare(spec);
}

}  // namespace

void readParamsSection(Reader& r, const YAML::Node& section) {
  if (!section.IsMap()) {
    r.error(section, "params: is a map of name: {type, default, min, max, unit}");
    return;
  }
  for (const auto& kv : section) readParam(r, kv.first, kv.second);
}

// Reads a setpoint literal for `spec` (used by tuners.cpp through the declaration below).
std::optional<Value> setpointLiteral(const ParamSpec& spec, const YAML::Node& n) {
  return literalOf(spec.type, n);
}

}  // namespace tactics_detail

Tactics::Tactics(std::unique_ptr<TacticsData> data) : data_(std::move(data)) {}
Tactics::~Tactics() = default;

const ParamTable& Tactics::params() const { return *data_->table; }

std::vector<std::string> Tactics::flagNames() const {
  std::vector<std::string> out;
  for (const auto& f : data_->flags) out.push_back(f.name);
  return out;
}

std::vector<std::string> Tactics::tunerNames() const {
  std::vector<std::string> out;
  for (const auto& t : data_->tuners) out.push_back(t.name);
  return out;
}

std::unique_ptr<Tactics> Tactics::load(const std::string& path, BlackboardSchema& schema,
                                       ParamTable& params, Diagnostics& diag,
                                       const TacticsOptions& options) {
  std::ifstream in(path);
  if (!in) {
    diag.error({path, 0, 0}, "cannot open tactics file");
    return nullptr;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, schema, params, diag, options);
}

std::unique_ptr<Tactics> Tactics::parse(const std::string& text, const std::string& path,
                                        BlackboardSchema& schema, ParamTable& params,
                                        Diagnostics& diag, const TacticsOptions& options) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diag.error({path, e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + e.msg);
    return nullptr;
  }
  auto data = std::make_unique<TacticsData>();
  data->path = path;
  data->table = &params;
  if (options.scripts) {
    data->scripts = options.scripts;
  } else {
    data->ownScripts = makeLuaScriptCompiler();
    data->scripts = data->ownScripts.get();
  }
  Diagnostics local;
  tactics_detail::Reader r{path, schema, params, local, *data, {}};
  if (root.IsNull()) {
    // An empty file composes defaults only.
  } else if (!root.IsMap()) {
    r.error(root, "a tactics file is a map with params:, director: and tuners:");
  } else {
    try {
      r.onlyKeys(root, {"params", "director", "tuners"}, "a tactics file");
      // params first: the director and tuners refer to them, whatever order the file uses.
      if (const YAML::Node p = root["params"]) tactics_detail::readParamsSection(r, p);
      if (const YAML::Node d = root["director"]) tactics_detail::readDirector(r, d);
      if (const YAML::Node t = root["tuners"]) tactics_detail::readTuners(r, t);
      tactics_detail::checkTuners(r);
    } catch (const YAML::Exception& e) {
      // A shape the readers did not expect (they check most): report, never crash.
      local.error({path, e.mark.line + 1, e.mark.column + 1},
                  "unexpected YAML structure: " + e.msg);
    }
  }
  diag.append(local);
  if (!local.empty()) return nullptr;
  return std::unique_ptr<Tactics>(new Tactics(std::move(data)));
}

}  // namespace libero
