#include "cli/scripted_world.hpp"

#include <yaml-cpp/yaml.h>

namespace libero::cli {

namespace {
SourceLocation at(const std::string& path, const YAML::Node& n) {
  return {path, n.Mark().line + 1, n.Mark().column + 1};
}
}  // namespace

bool ScriptedWorld::load(const std::string& path, BlackboardSchema& schema, Diagnostics& diag) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    diag.error({path, 0, 0}, "cannot open world file");
    return false;
  } catch (const YAML::Exception& e) {
    diag.error({path, e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + e.msg);
    return false;
  }
  if (!root.IsMap()) {
    diag.error(at(path, root), "a world file is a map with 'initial' and 'at'");
    return false;
  }
  auto readValues = [&](int tick, const YAML::Node& values) {
    if (!values.IsMap()) {
      diag.error(at(path, values), "expected a map of blackboard key: value");
      return;
    }
    for (const auto& kv : values) {
      Assignment a;
      a.key = kv.first.as<std::string>();
      a.where = at(path, kv.first);
      const YAML::Node& v = kv.second;
      ValueType guess = ValueType::String;
      if (v.IsSequence() && (v.size() == 2 || v.size() == 3)) {
        for (std::size_t i = 0; i < v.size(); ++i)
          a.text += (i ? ";" : "") + v[i].as<std::string>();
        guess = v.size() == 2 ? ValueType::Vec2 : ValueType::Pose2;
      } else if (v.IsScalar()) {
        a.text = v.as<std::string>();
        if (a.text == "true" || a.text == "false")
          guess = ValueType::Bool;
        else if (parseLiteral(ValueType::Double, a.text))
          guess = ValueType::Double;
      } else {
        diag.error(at(path, v),
                   "value of '" + a.key + "' must be a scalar, [x, y] or [x, y, theta]");
        continue;
      }
      if (schema.find(a.key) == kNoSlot) schema.declare(a.key, guess, Scope::World);
      at_[tick].push_back(std::move(a));
    }
  };
  // A key or a value of the wrong shape (a list where a name belongs) makes yaml-cpp throw from
  // as<>: reported at its place, like any other mistake.
  try {
    for (const auto& kv : root) {
      std::string key = kv.first.as<std::string>();
      if (key == "rate")
        rate_ = kv.second.as<double>(0);
      else if (key == "seed")
        seed_ = kv.second.as<std::uint64_t>(1);
      else if (key == "initial")
        readValues(-1, kv.second);
      else if (key == "at") {
        if (!kv.second.IsMap()) {
          diag.error(at(path, kv.second), "'at' maps tick numbers to values");
          continue;
        }
        for (const auto& t : kv.second) {
          int tick = -1;
          try {
            tick = t.first.as<int>();
          } catch (const YAML::Exception&) {
            diag.error(at(path, t.first),
                       "'" + t.first.as<std::string>() + "' is not a tick number");
            continue;
          }
          readValues(tick, t.second);
        }
      } else {
        diag.error(at(path, kv.first), "unknown key '" + key + "'",
                   didYouMean(key, {"rate", "seed", "initial", "at"}));
      }
    }
  } catch (const YAML::Exception& e) {
    diag.error({path, e.mark.line + 1, e.mark.column + 1}, "expected a plain value here", e.msg);
  }
  return diag.empty();
}

bool ScriptedWorld::check(const BlackboardSchema& schema, Diagnostics& diag) {
  for (auto& [tick, list] : at_) {
    for (auto& a : list) {
      a.slot = schema.find(a.key);
      ValueType t = schema.info(a.slot).type;
      auto v = parseLiteral(t == ValueType::Any ? ValueType::String : t, a.text);
      if (t == ValueType::Int && !v) {  // a whole double like 3.0 is fine for an int entry
        if (auto d = parseLiteral(ValueType::Double, a.text))
          v = Value(static_cast<std::int64_t>(std::get<double>(*d)));
      }
      if (!v) {
        diag.error(a.where, "'" + a.text + "' is not a valid " + std::string(toString(t)) +
                                " for '" + a.key + "'");
        continue;
      }
      a.value = *v;
    }
  }
  return diag.empty();
}

void ScriptedWorld::apply(int tick, Blackboard& bb) const {
  bb.sync();
  if (tick == 0) {
    if (auto it = at_.find(-1); it != at_.end())
      for (const auto& a : it->second) bb.setValue(a.slot, a.value);
  }
  if (auto it = at_.find(tick); it != at_.end())
    for (const auto& a : it->second) bb.setValue(a.slot, a.value);
}

}  // namespace libero::cli
