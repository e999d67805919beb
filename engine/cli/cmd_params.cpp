// `libero params FILE [--explain] [--tactics T.yaml] [--world W.yaml] [--flag NAME=BOOL]...
// [--role NAME=VALUE]... [--set NAME=VALUE]...`: list the declared parameters or, with --explain,
// show for the given world and flags each parameter's layers (default -> role -> tuners ->
// override) and the winner. FILE is a role file (its behaviour is built, so every skill declares
// its parameters, and its params: are the role layer) or a tactics file.
#include <libero/roles.hpp>
#include <libero/tactics.hpp>

#include "cli/scripted_world.hpp"
#include "cli/session.hpp"
#include "command.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <iostream>

namespace libero::cli {
namespace {

struct Opts {
  std::string file, tactics, world;
  bool explain = false;
  std::vector<std::string> flags, role, set;
};

bool splitAssignment(const std::string& text, std::string& name, std::string& value) {
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  name = text.substr(0, eq);
  value = text.substr(eq + 1);
  return true;
}

std::string show(const Value& v) {
  if (std::holds_alternative<std::monostate>(v)) return "-";
  return formatValue(v);
}

// A role file names a behaviour; a tactics file has only params:, director: and tuners:.
bool isRoleFile(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && (root["behavior"] || root["role"]);
  } catch (const YAML::Exception&) {
    return false;  // the loader that reads it reports the problem with its position
  }
}

// name=value pairs as text values of the parameters they name (parsed by the composer).
void addTextValues(const std::vector<std::string>& items, const char* option,
                   std::map<std::string, ParamText>& out, Diagnostics& diag) {
  for (const auto& item : items) {
    std::string name, value;
    if (!splitAssignment(item, name, value))
      diag.error({option, 0, 0}, "'" + item + "': expected NAME=VALUE");
    else
      out[name] = {value, {option, 0, 0}};
  }
}

void printExplanation(const ParamExplanation& e) {
  const bool numeric = e.type == ValueType::Int || e.type == ValueType::Double;
  std::printf("%s  (%s%s%s)\n", e.name.c_str(), std::string(toString(e.type)).c_str(),
              numeric ? " in " : "", numeric ? e.range.c_str() : "");
  std::printf("  %-9s %s\n", "default", show(e.defaultValue).c_str());
  std::printf("  %-9s %s\n", "role", e.role ? show(*e.role).c_str() : "-");
  for (const auto& t : e.tuners) {
    std::string setpoint = std::string(toString(t.mode)) + " " + show(t.value);
    if (t.mode == MergeMode::Blend) setpoint += " weight " + formatValue(Value(t.weight));
    std::string effect = t.active ? "-> " + show(t.result) : "(inactive)";
    std::printf("  %-9s %-16s %-22s prio %-4d %s\n", "tuner", t.tuner.c_str(), setpoint.c_str(),
                t.priority, effect.c_str());
  }
  if (e.clamped) std::printf("  %-9s to the range\n", "clamped");
  std::printf("  %-9s %s\n", "override", e.override ? show(*e.override).c_str() : "-");
  std::printf("  = %s  (%s)\n", show(e.final).c_str(), e.winner.c_str());
}

// The pinned flags, the role layer and the overrides of the command line; errors go to diag.
void configure(const Opts& o, const RoleDef* role, const Tactics* tactics, Session& session,
               ParameterComposer& composer, Diagnostics& diag) {
  for (const auto& f : o.flags) {
    std::string name, value;
    auto b = splitAssignment(f, name, value) ? parseLiteral(ValueType::Bool, value) : std::nullopt;
    if (!b)
      diag.error({"--flag", 0, 0}, "'" + f + "': expected NAME=true or NAME=false");
    else if (!composer.forceFlag(name, std::get<bool>(*b)))
      diag.error({"--flag", 0, 0}, "unknown flag '" + name + "'",
                 tactics ? didYouMean(name, tactics->flagNames())
                         : "no tactics file is loaded (--tactics FILE)");
  }
  // The role file's params: at their own positions, then --role on top.
  std::map<std::string, ParamText> roleValues;
  if (role)
    for (const auto& [name, setting] : role->params)
      roleValues[name] = {setting.value, setting.where};
  addTextValues(o.role, "--role", roleValues, diag);
  composer.setRoleLayer(roleValues, diag);
  std::map<std::string, ParamText> overrides;
  addTextValues(o.set, "--set", overrides, diag);
  for (const auto& [name, text] : overrides) {
    ParamId id = session.params.find(name);
    if (id == kNoParam) {
      diag.error(text.where, "unknown parameter '" + name + "'",
                 didYouMean(name, session.params.names()));
      continue;
    }
    auto v = parseLiteral(session.params.spec(id).type, text.value);
    if (!v)
      diag.error(text.where, "'" + text.value + "' is not a " +
                                 std::string(toString(session.params.spec(id).type)));
    else
      composer.setOverride(name, *v, diag);
  }
}

int params(const Opts& o) {
  Session session;
  Diagnostics diag;
  ScriptedWorld world;
  if (!o.world.empty() && !world.load(o.world, session.schema, diag)) {
    std::cerr << diag.str();
    return 1;
  }
  RoleDef role;
  const bool hasRole = isRoleFile(o.file);
  if (hasRole && !loadRole(o.file, role, diag)) {
    std::cerr << diag.str();
    return 1;
  }
  const std::string tacticsPath = hasRole ? o.tactics : o.file;
  if (!hasRole && !o.tactics.empty())
    diag.error({"--tactics", 0, 0}, "FILE is a tactics file already");
  // Tactics first, then the behaviour, in the order a match loads a team (TeamRuntime::build).
  std::unique_ptr<Tactics> tactics;
  if (!tacticsPath.empty())
    tactics = Tactics::load(tacticsPath, session.schema, session.params, diag);
  if (hasRole && diag.empty()) session.build({role.behavior}, role.main, diag, role.mainWhere);
  if (!diag.empty() || !world.check(session.schema, diag)) {
    std::cerr << diag.str();
    return 1;
  }
  ParameterComposer composer(session.params, tactics.get());
  configure(o, hasRole ? &role : nullptr, tactics.get(), session, composer, diag);
  if (!diag.empty()) {
    std::cerr << diag.str();
    return 1;
  }
  std::printf("%s: %zu parameters, %zu flags, %zu tuners%s%s\n", o.file.c_str(),
              session.params.size(), tactics ? tactics->flagNames().size() : 0,
              tactics ? tactics->tunerNames().size() : 0, hasRole && tactics ? " from " : "",
              hasRole && tactics ? tacticsPath.c_str() : "");
  Blackboard bb(session.schema);
  world.apply(0, bb);
  Parameters values(session.params);
  TickContext ctx;
  ctx.blackboard = &bb;
  ctx.params = &values;
  composer.compose(ctx, values);  // runs the director: the flags are on the blackboard now
  std::string flags;
  for (const auto& name : tactics ? tactics->flagNames() : std::vector<std::string>{}) {
    const bool* v = bb.get<bool>(session.schema.find(name));
    flags += (flags.empty() ? "" : ", ") + name + "=" + (v && *v ? "true" : "false");
  }
  std::printf("flags: %s\n", flags.empty() ? "-" : flags.c_str());
  for (const auto& e : composer.explain(ctx)) {
    if (o.explain) {
      std::printf("\n");
      printExplanation(e);
    } else {
      std::printf("  %-28s %-8s %-26s default %s\n", e.name.c_str(),
                  std::string(toString(e.type)).c_str(), e.range.c_str(),
                  show(e.defaultValue).c_str());
    }
  }
  return 0;
}

const CommandRegistration reg{
    {"params",
     "List a role's or tactics file's parameters or explain how they compose for a world and flags",
     [](CLI::App& sub) {
       auto o = std::make_shared<Opts>();
       sub.add_option("file", o->file,
                      "a role file (its behaviour's skills and its params:) or a tactics file")
           ->required();
       sub.add_flag("--explain", o->explain, "print each parameter's layers and the winner");
       sub.add_option("--tactics", o->tactics,
                      "the team's tactics file (director and tuners) for a role file");
       sub.add_option("--world", o->world,
                      "YAML file of blackboard values (as for libero tick; 'initial' and tick 0)");
       sub.add_option("--flag", o->flags, "pin a director flag: NAME=true|false (repeatable)");
       sub.add_option("--role", o->role, "a role-layer value: NAME=VALUE (repeatable)");
       sub.add_option("--set", o->set, "an explicit override: NAME=VALUE (repeatable)");
       return [o] { return params(*o); };
     }}};

}  // namespace
}  // namespace libero::cli
