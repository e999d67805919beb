#pragma once
// A team of one robot for composition tests: schema with the world keys, parameter table, a
// blackboard and tick context, a trace that records flag and parameter events.
#include <libero/tactics.hpp>
#include <libero/trace.hpp>
#include <libero/world_keys.hpp>

#include "fake_scripts.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

namespace libero::test {

struct RecordingTrace final : TraceSink {
  struct Event {
    std::string name;
    Value value;
    std::string source;
  };
  std::vector<Event> params, flags;
  std::vector<std::string> errors;
  void parameter(std::string_view name, const Value& value, std::string_view source) override {
    params.push_back({std::string(name), value, std::string(source)});
  }
  void flag(std::string_view name, bool value) override {
    flags.push_back({std::string(name), Value(value), {}});
  }
  void error(const NodeInfo*, std::string_view message) override { errors.emplace_back(message); }
  void clear() { params.clear(), flags.clear(), errors.clear(); }
  const Event* param(const std::string& name) const {
    for (const auto& e : params)
      if (e.name == name) return &e;
    return nullptr;
  }
};

struct TacticsRig {
  BlackboardSchema schema;
  ParamTable table;
  FakeScripts scripts;
  WorldSlots world = declareWorldKeys(schema);
  std::unique_ptr<Tactics> tactics;
  std::unique_ptr<Blackboard> bb;
  std::unique_ptr<ParameterComposer> composer;
  Parameters values;
  RecordingTrace trace;
  Diagnostics diag;

  // Loads the text; false (with diag) on error.
  bool load(const std::string& yaml) {
    TacticsOptions o;
    o.scripts = &scripts;
    tactics = Tactics::parse(yaml, "tactics.yaml", schema, table, diag, o);
    if (!tactics) return false;
    bb = std::make_unique<Blackboard>(schema);
    composer = std::make_unique<ParameterComposer>(table, tactics.get());
    values = Parameters(table);
    return true;
  }
  void mustLoad(const std::string& yaml) {
    INFO(diag.str());
    bool ok = load(yaml);
    INFO(diag.str());
    REQUIRE(ok);
  }
  // One compose at time t (seconds).
  void compose(double t) {
    bb->sync();
    TickContext ctx;
    ctx.time = t;
    ctx.blackboard = bb.get();
    ctx.params = &values;
    ctx.trace = &trace;
    composer->compose(ctx, values);
  }
  void set(const std::string& key, const Value& v) { bb->setValue(schema.find(key), v); }
  bool flag(const std::string& name) const { return *bb->get<bool>(schema.find(name)); }
  double number(const std::string& param) const {
    const Value& v = values.value(table.find(param));
    if (auto d = std::get_if<double>(&v)) return *d;
    return static_cast<double>(std::get<std::int64_t>(v));
  }
  // The error message, for checks on file:line:col.
  std::string errors() const { return diag.str(); }
};

}  // namespace libero::test
