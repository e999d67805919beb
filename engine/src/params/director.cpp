// The director: rules that turn game state into context flags, written into the robot's
// blackboard as bool entries named after the flag. Reading `director: {flags: {...}}`.
#include "params/reader.hpp"

namespace libero::tactics_detail {

namespace {

// `index`: the flag's position in the file; it may read the flags before it.
void readFlag(Reader& r, std::size_t index, const YAML::Node& key, const YAML::Node& body) {
  FlagRule rule;
  rule.name = scalarText(key);
  rule.where = r.at(key);
  for (const auto& f : r.data.flags) {
    if (f.name == rule.name) {
      r.error(key, "flag '" + rule.name + "' is defined twice", "first at " + f.where.str());
      return;
    }
  }
  bool ok = true;
  if (body.IsScalar()) {
    // Short form: `isDesperate: "score_diff < 0 and time_left < 180"`.
    ok = r.condition(body, rule.when, index, "flag");
  } else if (body.IsMap()) {
    if (!r.onlyKeys(body, {"when", "on", "off", "hold", "description"}, "a flag")) return;
    const YAML::Node when = body["when"], on = body["on"], off = body["off"];
    if (when && (on || off)) {
      r.error(on ? on : off, "flag '" + rule.name + "' has both when: and on:/off:; use one form");
      return;
    }
    if (!when && !(on && off)) {
      r.error(key, "flag '" + rule.name + "' needs when: or both on: and off:",
              on    ? "add off: (the condition that turns it off)"
              : off ? "add on:"
                    : "");
      return;
    }
    if (when) {
      ok = r.condition(when, rule.when, index, "flag");
    } else {
      rule.hysteresis = true;
      ok = r.condition(on, rule.on, index, "flag") & r.condition(off, rule.off, index, "flag");
    }
    if (const YAML::Node hold = body["hold"]) {
      auto v = hold.IsScalar() ? parseLiteral(ValueType::Double, hold.Scalar()) : std::nullopt;
      if (!v || std::get<double>(*v) < 0) {
        r.error(hold, "hold: is a duration in seconds (a number >= 0)");
        ok = false;
      } else {
        rule.hold = std::get<double>(*v);
      }
    }
  } else {
    r.error(body,
            "flag '" + rule.name + "' is a condition or a map {when:, hold:} / {on:, off:, hold:}");
    return;
  }
  rule.slot = r.schema.declare(rule.name, ValueType::Bool, Scope::Robot);
  if (rule.slot == kNoSlot) {
    r.error(key, "flag '" + rule.name + "' clashes with a blackboard entry of another type");
    ok = false;
  }
  // Keep the flag even when its condition failed, so that later references do not also fail.
  if (!ok) rule.when = Condition{};
  r.data.flags.push_back(std::move(rule));
}

}  // namespace

void readDirector(Reader& r, const YAML::Node& section) {
  if (!section.IsMap()) {
    r.error(section, "director: is a map with flags:");
    return;
  }
  if (!r.onlyKeys(section, {"flags"}, "director")) return;
  const YAML::Node flags = section["flags"];
  if (!flags) return;
  if (!flags.IsMap()) {
    r.error(flags, "flags: is a map of name: {when: ...} or name: {on: ..., off: ...}");
    return;
  }
  for (const auto& kv : flags) r.flagOrder.push_back(scalarText(kv.first));
  std::size_t index = 0;
  for (const auto& kv : flags) readFlag(r, index++, kv.first, kv.second);
}

}  // namespace libero::tactics_detail

namespace libero {

// Evaluates every flag in file order and writes it to the blackboard, so that later flags and
// the tuners read this tick's value.
void ParameterComposer::runDirector(TickContext& ctx) {
  constexpr double kTimeEpsilon = 1e-9;  // ticks at 1/30 s must not miss a hold by rounding
  for (std::size_t i = 0; i < data_->flags.size(); ++i) {
    const FlagRule& rule = data_->flags[i];
    FlagState& st = flags_[i];
    if (st.forced >= 0) {
      st.value = st.forced != 0;
    } else {
      bool wanted = st.value;
      try {
        // Hysteresis: while off only `on` is evaluated, while on only `off`.
        wanted = rule.hysteresis ? (st.value ? !rule.off.eval(ctx) : rule.on.eval(ctx))
                                 : rule.when.eval(ctx);
      } catch (const std::exception& e) {
        if (ctx.trace) ctx.trace->error(nullptr, e.what());  // keep the previous value
      }
      const bool held = st.changed && ctx.time - st.changedAt + kTimeEpsilon < rule.hold;
      if (wanted != st.value && !held) {
        st.value = wanted;
        st.changed = true;
        st.changedAt = ctx.time;
      }
    }
    ctx.bb().set(rule.slot, st.value);
    if (ctx.trace) ctx.trace->flag(rule.name, st.value);
  }
}

}  // namespace libero
