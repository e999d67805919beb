// Tuners: tactics that, while their condition holds, contribute setpoints to parameters.
// Reading `tuners: [...]`, then checking names, exclusive_with and override conflicts, and
// ordering every parameter's setpoints for the composer.
#include "params/reader.hpp"

#include <algorithm>

namespace libero::tactics_detail {

std::optional<Value> setpointLiteral(const ParamSpec& spec, const YAML::Node& n);

namespace {

const std::vector<std::string> kModes = {"override", "min", "max", "sum", "blend"};

std::optional<MergeMode> modeFromString(const std::string& s) {
  for (std::size_t i = 0; i < kModes.size(); ++i)
    if (kModes[i] == s) return static_cast<MergeMode>(i);
  return std::nullopt;
}

bool looksBool(const std::string& s) { return s == "true" || s == "false"; }

// `param: value`, `param: "lua expression"`, `param: {mode: value}`, `param: {blend: v, weight:
// w}`.
bool readSetpoint(Reader& r, const Tuner& tuner, const YAML::Node& key, const YAML::Node& body,
                  Setpoint& sp) {
  sp.param = r.param(key);
  if (sp.param == kNoParam) return false;
  const ParamSpec& spec = r.params.spec(sp.param);
  sp.where = r.at(body);
  YAML::Node value = body;
  if (body.IsMap()) {
    for (const auto& kv : body) {
      std::string k = scalarText(kv.first);
      if (k != "weight" && !modeFromString(k)) {
        r.error(kv.first,
                "unknown merge mode '" + k +
                    "' (expected override, min, max, sum or blend; blend takes weight:)",
                didYouMean(k, kModes));
        return false;
      }
    }
    int modes = 0;
    for (const auto& kv : body) {
      std::string k = scalarText(kv.first);
      if (k == "weight") continue;
      sp.mode = *modeFromString(k);
      value.reset(kv.second);  // (assignment would overwrite the node `value` refers to)
      ++modes;
    }
    if (modes != 1) {
      r.error(body, "a setpoint has exactly one merge mode (override, min, max, sum or blend)");
      return false;
    }
    if (const YAML::Node w = body["weight"]) {
      auto wv = w.IsScalar() ? parseLiteral(ValueType::Double, w.Scalar()) : std::nullopt;
      if (sp.mode != MergeMode::Blend) {
        r.error(w, "weight: belongs to blend setpoints only");
        return false;
      }
      if (!wv || std::get<double>(*wv) < 0 || std::get<double>(*wv) > 1) {
        r.error(w, "weight: is a number in [0, 1] (the share of the setpoint in the blend)");
        return false;
      }
      sp.weight = std::get<double>(*wv);
    } else if (sp.mode == MergeMode::Blend) {
      r.error(body, "a blend setpoint needs weight: (in [0, 1])", "e.g. {blend: 1.0, weight: 0.5}");
      return false;
    }
    sp.where = r.at(value);
  }
  const std::string pname = spec.name;
  if (sp.mode != MergeMode::Override && !isNumeric(spec.type)) {
    r.error(body,
            "merge mode '" + std::string(toString(sp.mode)) + "' needs a number; '" + pname +
                "' is a " + std::string(toString(spec.type)),
            "use override");
    return false;
  }
  if (auto lit = setpointLiteral(spec, value)) {
    sp.literal = *lit;
    if (auto d = numericValue(sp.literal)) sp.number = *d;
    // A sum's literal is a difference, not a value of the parameter: only its result is clamped.
    if (sp.mode != MergeMode::Sum && !inRange(spec, sp.literal)) {
      r.error(value, "tuner '" + tuner.name + "' sets '" + pname + "' to " +
                         formatValue(sp.literal) + ", outside its range " + describeRange(spec));
      return false;
    }
    return true;
  }
  // Not a literal of the parameter's type: a Lua expression, for numbers only.
  if (!value.IsScalar() || !isNumeric(spec.type) || looksBool(value.Scalar())) {
    std::string got = value.IsScalar() ? "'" + value.Scalar() + "'" : std::string("a list or map");
    r.error(value,
            "'" + pname + "' is a " + std::string(toString(spec.type)) +
                (spec.unit.empty() ? "" : " (" + spec.unit + ")") + "; " + got + " is not one",
            isNumeric(spec.type) ? "write a number or a Lua expression" : "");
    return false;
  }
  sp.expr = r.number(value.Scalar(), sp.where);
  return sp.expr != nullptr;
}

void readTuner(Reader& r, const YAML::Node& body) {
  if (!body.IsMap()) {
    r.error(body, "a tuner is a map {name:, when:, priority:, set: {...}}");
    return;
  }
  if (!r.onlyKeys(body, {"name", "when", "priority", "set", "exclusive_with", "description"},
                  "a tuner"))
    return;
  Tuner t;
  t.where = r.at(body);
  const YAML::Node name = body["name"];
  if (!name || !name.IsScalar() || name.Scalar().empty()) {
    r.error(body, "a tuner needs a name:");
    return;
  }
  t.name = name.Scalar();
  t.where = r.at(name);
  bool ok = true;
  if (const YAML::Node when = body["when"])
    ok = r.condition(when, t.when, r.flagOrder.size(), "tuner");
  if (const YAML::Node p = body["priority"]) {
    auto v = p.IsScalar() ? parseLiteral(ValueType::Int, p.Scalar()) : std::nullopt;
    if (!v) {
      r.error(p, "priority: is a whole number (higher wins)");
      ok = false;
    } else {
      t.priority = static_cast<int>(std::get<std::int64_t>(*v));
    }
  }
  if (const YAML::Node ex = body["exclusive_with"]) {
    auto add = [&](const YAML::Node& n) {
      t.exclusiveWith.push_back(scalarText(n));
      t.exclusiveWhere.push_back(r.at(n));
    };
    if (ex.IsSequence()) {
      for (const auto& n : ex) add(n);
    } else if (ex.IsScalar()) {
      add(ex);
    } else {
      r.error(ex, "exclusive_with: is a tuner name or a list of names");
    }
  }
  const YAML::Node set = body["set"];
  if (!set || !set.IsMap()) {
    r.error(set ? set : name, "tuner '" + t.name + "' needs set: {parameter: value, ...}");
    ok = false;
  } else {
    for (const auto& kv : set) {
      for (const auto& other : t.set) {
        if (r.params.spec(other.param).name == scalarText(kv.first)) {
          r.error(kv.first, "tuner '" + t.name + "' sets '" + scalarText(kv.first) + "' twice");
          ok = false;
        }
      }
      Setpoint sp;
      if (readSetpoint(r, t, kv.first, kv.second, sp))
        t.set.push_back(std::move(sp));
      else
        ok = false;
    }
  }
  (void)ok;  // errors are in the diagnostics; keep the tuner so that its name still resolves
  r.data.tuners.push_back(std::move(t));
}

bool exclusive(const Tuner& a, const Tuner& b) {
  auto names = [](const Tuner& t, const std::string& n) {
    return std::find(t.exclusiveWith.begin(), t.exclusiveWith.end(), n) != t.exclusiveWith.end();
  };
  return names(a, b.name) || names(b, a.name);
}

}  // namespace

void readTuners(Reader& r, const YAML::Node& section) {
  if (!section.IsSequence()) {
    r.error(section, "tuners: is a list of {name:, when:, priority:, set:}");
    return;
  }
  for (const auto& t : section) readTuner(r, t);
}

void checkTuners(Reader& r) {
  auto& tuners = r.data.tuners;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < tuners.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (tuners[j].name == tuners[i].name)
        r.diag.error(tuners[i].where, "duplicate tuner name '" + tuners[i].name + "'",
                     "first defined at " + tuners[j].where.str());
    names.push_back(tuners[i].name);
  }
  for (const auto& t : tuners)
    for (std::size_t k = 0; k < t.exclusiveWith.size(); ++k)
      if (std::find(names.begin(), names.end(), t.exclusiveWith[k]) == names.end())
        r.diag.error(t.exclusiveWhere[k],
                     "exclusive_with: unknown tuner '" + t.exclusiveWith[k] + "'",
                     didYouMean(t.exclusiveWith[k], names));
  // Equal-priority overrides of one parameter have no principled winner: a load error unless
  // the author states that the two tuners are never active together.
  for (std::size_t i = 0; i < tuners.size(); ++i) {
    for (std::size_t j = i + 1; j < tuners.size(); ++j) {
      const Tuner &a = tuners[i], &b = tuners[j];
      if (a.priority != b.priority) continue;
      for (const auto& sa : a.set) {
        if (sa.mode != MergeMode::Override) continue;
        for (const auto& sb : b.set) {
          if (sb.mode != MergeMode::Override || sb.param != sa.param) continue;
          const std::string& p = r.params.spec(sa.param).name;
          if (!exclusive(a, b)) {
            r.diag.error(
                sb.where,
                "tuners '" + a.name + "' (" + sa.where.str() + ") and '" + b.name +
                    "' both override '" + p + "' at priority " + std::to_string(a.priority),
                "give them different priorities, another merge mode, or declare exclusive_with: " +
                    a.name + " in " + b.name + " if they are never active together");
          } else {
            r.data.conflicts.push_back(
                {sa.param, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j),
                 "tuners '" + a.name + "' and '" + b.name + "' are both active and override '" + p +
                     "' at priority " + std::to_string(a.priority) + "; '" + a.name +
                     "' (defined first) wins"});
          }
        }
      }
    }
  }
  // Merge order per parameter: priority ascending; among equal priorities the tuner defined
  // first comes last, so it has the last word (the documented tie-break).
  const std::size_t n = r.params.size();
  std::vector<std::vector<Contribution>> per(n);
  for (std::uint32_t ti = 0; ti < tuners.size(); ++ti)
    for (const auto& sp : tuners[ti].set)
      per[sp.param].push_back(
          {ti, sp.mode, tuners[ti].priority, sp.number, sp.weight, sp.expr, &sp});
  r.data.begin.assign(n + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    std::stable_sort(per[p].begin(), per[p].end(),
                     [&](const Contribution& x, const Contribution& y) {
                       int px = tuners[x.tuner].priority, py = tuners[y.tuner].priority;
                       return px != py ? px < py : x.tuner > y.tuner;
                     });
    r.data.begin[p] = static_cast<std::uint32_t>(r.data.contributions.size());
    r.data.contributions.insert(r.data.contributions.end(), per[p].begin(), per[p].end());
  }
  r.data.begin[n] = static_cast<std::uint32_t>(r.data.contributions.size());
  r.data.sources.clear();
  for (const auto& t : tuners) {
    r.data.sources.push_back(t.name);
    r.data.sources.push_back(t.name + " (clamped)");
  }
}

}  // namespace libero::tactics_detail
