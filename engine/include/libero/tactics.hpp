#pragma once
// Director–Tuner–Engine parameter composition (docs/parameters.md).
//
// A tactics file declares team-wide parameters, director flags (context computed from the game
// state) and tuners (setpoints that apply while a condition over the flags holds). `Tactics` is
// the compiled, immutable file, shared by every robot of a team; `ParameterComposer` is one
// robot's composition: its role layer, its explicit overrides, its director state (hysteresis,
// hold timers) and the last winner of every parameter. It runs once per robot per tick, from
// `Agent::beforeTick`, and writes the robot's `Parameters`.
#include <libero/agent.hpp>
#include <libero/blackboard.hpp>
#include <libero/context.hpp>
#include <libero/error.hpp>
#include <libero/params.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace libero {

class ScriptCompiler;
struct TacticsData;

struct TacticsOptions {
  // The compiler for Lua conditions and setpoint expressions. Null: the Tactics owns a Lua
  // compiler of its own. A caller-provided compiler must outlive the Tactics.
  ScriptCompiler* scripts = nullptr;
};

// How a tuner's setpoint merges into the value composed below it.
enum class MergeMode : std::uint8_t { Override, Min, Max, Sum, Blend };
std::string_view toString(MergeMode m);

class Tactics {
 public:
  // Reads a tactics file (YAML). Declares its `params:` in `params`, its flags as Robot-scope
  // bool entries in `schema`. Returns null with diagnostics (file:line:col) on any error.
  static std::unique_ptr<Tactics> load(const std::string& path, BlackboardSchema& schema,
                                       ParamTable& params, Diagnostics& diag,
                                       const TacticsOptions& options = {});
  // The same from text (tests, embedded files); `path` names the text in diagnostics.
  static std::unique_ptr<Tactics> parse(const std::string& text, const std::string& path,
                                        BlackboardSchema& schema, ParamTable& params,
                                        Diagnostics& diag, const TacticsOptions& options = {});
  ~Tactics();

  const ParamTable& params() const;
  std::vector<std::string> flagNames() const;   // in evaluation order
  std::vector<std::string> tunerNames() const;  // in definition order
  const TacticsData& data() const { return *data_; }

 private:
  explicit Tactics(std::unique_ptr<TacticsData> data);
  std::unique_ptr<TacticsData> data_;
};

// One layer's or one tuner's part in a parameter's value, for `explain`.
struct ParamContribution {
  std::string tuner;
  MergeMode mode = MergeMode::Override;
  int priority = 0;
  double weight = 1;    // blend only
  bool active = false;  // the tuner's condition held
  Value value;          // the setpoint (evaluated when active and computed)
  Value result;         // the parameter's value after this setpoint merged (active only)
};

struct ParamExplanation {
  std::string name, unit;
  ValueType type = ValueType::Double;
  double min = 0, max = 0;
  std::string range;  // "[0.05, 0.5] m/s", or the type name for non-numeric parameters
  Value defaultValue;
  std::optional<Value> role;
  std::vector<ParamContribution> tuners;  // in the order they apply
  bool clamped = false;                   // the tuners' result was outside the range
  std::optional<Value> override;
  Value final;
  std::string winner;  // "default", "role", "override" or a tuner's name
};

// A parameter value as written in a role file: text and where it was written.
struct ParamText {
  std::string value;
  SourceLocation where;
};

class ParameterComposer {
 public:
  // `tactics` may be null: then only defaults, role layer and overrides compose.
  ParameterComposer(const ParamTable& table, const Tactics* tactics);

  // The role file's `params:` map, replacing the previous role layer. Every name must be a
  // declared parameter, every value of its type and inside its range; on error nothing changes.
  bool setRoleLayer(const std::map<std::string, Value>& values, Diagnostics& diag,
                    const SourceLocation& where = {});
  // The same from a role file's text values (parsed as each parameter's type; errors at their
  // own locations).
  bool setRoleLayer(const std::map<std::string, ParamText>& values, Diagnostics& diag);
  // An explicit override (command line, test scenario): beats every other layer.
  bool setOverride(const std::string& name, const Value& value, Diagnostics& diag);
  void clearOverride(const std::string& name);
  // Pins a director flag to a value (tests, `libero params --flag`); the director no longer
  // evaluates it. False when there is no such flag.
  bool forceFlag(const std::string& name, bool value);

  // Director -> tuners -> composition, once per tick: writes the flags into the blackboard of
  // `ctx` and the composed values into `out`. Traces every flag and every parameter whose value
  // or winner changed. No allocation in steady state.
  void compose(TickContext& ctx, Parameters& out);
  // Sets agent.beforeTick to compose into the agent's parameters. The composer must outlive it.
  void attach(Agent& agent);

  // Each parameter's layers for the flags currently on the blackboard of `ctx` (call after a
  // compose, which ran the director). Does not change the composer's state.
  std::vector<ParamExplanation> explain(TickContext& ctx) const;

 private:
  struct FlagState {
    bool value = false;
    bool changed = false;  // has changed at least once (the hold clock runs from then)
    double changedAt = 0;
    signed char forced = -1;  // -1: evaluated, 0/1: pinned
  };
  // What the tick needs of one parameter, rebuilt when a layer or the table changes.
  struct Plan {
    enum Kind : std::uint8_t { Double, Int, Other, Overridden } kind = Other;
    std::uint32_t baseSource = 0;
    std::uint32_t first = 0, count = 0;  // its contributions in the tactics' merge order
    double base = 0, min = 0, max = 0;
  };
  void sync();
  void rebuildPlan();
  void runDirector(TickContext& ctx);
  void evaluateTuners(TickContext& ctx);
  bool validate(ParamId id, const Value& v, const SourceLocation& where, Diagnostics& diag,
                const char* layer) const;

  const ParamTable& table_;
  const Tactics* tactics_;
  const TacticsData* data_;
  std::vector<std::optional<Value>> role_, override_;
  std::vector<FlagState> flags_;
  std::vector<unsigned char> active_;  // per tuner, this tick
  std::vector<std::uint32_t> source_;  // per parameter: the winner (composer_detail sources)
  std::vector<Plan> plan_;
  std::size_t synced_ = 0;
  bool planDirty_ = true;
};

}  // namespace libero
