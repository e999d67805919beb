#pragma once
// The worker's half of hot reload (docs/reload.md): from a snapshot of what is loaded and the
// list of changed files, builds and validates everything that uses them against private copies
// of each team's schema, parameter table and registry. Touches nothing the loop thread uses.
#include <libero/agent.hpp>
#include <libero/reloader.hpp>

#include "reload/warm.hpp"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace libero {

// What the worker builds from; copied under the reloader's lock.
struct ReloadJob {
  bool all = false;                  // rebuild everything, changed or not
  std::vector<std::string> changed;  // files whose time or size changed
  std::vector<TeamRuntime*> teams;
  std::vector<Reloader::Role> roles;
  std::vector<Reloader::LuaSkill> luaSkills;
  std::vector<std::shared_ptr<const Registry>> registries;  // per team
  std::vector<std::shared_ptr<BlackboardSchema>> schemas;   // copies, per team
  std::vector<std::shared_ptr<ParamTable>> params;          // copies, per team
  std::chrono::steady_clock::time_point seen;               // when the change was seen
  // Taken by the loop thread at the request, per role: the program its robots run and how many
  // do, so that the worker can make their instances ahead.
  std::vector<std::shared_ptr<const Program>> running;
  std::vector<std::size_t> players;
  // Per role, per robot playing it (in team order): the lineage of its instance.
  std::vector<std::vector<std::shared_ptr<const ProgramLineage>>> lineages;
};

struct TeamUpdate {
  std::size_t team = 0;  // index into ReloadJob::teams
  std::shared_ptr<BlackboardSchema> schema;
  std::shared_ptr<ParamTable> params;
  std::shared_ptr<const Registry> registry;
  std::shared_ptr<const Tactics> tactics;  // null: the tactics file did not change
  std::vector<SlotId> schemaChanged;  // existing slots the build changed (BlackboardSchema::extend)
  // Whether the copies differ from the team's tables at all: most edits declare nothing, and the
  // swap then does not even call extend (its code is not in the loop thread's cache).
  bool schemaGrows = false, paramsGrow = false;
};

struct RoleUpdate {
  std::size_t role = 0;  // index into ReloadJob::roles
  RoleDef def;
  bool paramsChanged = false;  // the role file's `params:` differ: robots playing it take them
  std::shared_ptr<const Program> program;
  std::vector<std::string> files, kinds;
  std::vector<PreparedInstance> prepared;  // one per robot playing the role at the request
};

struct ReloadResult {
  bool nothing = false;  // nothing uses the changed files
  bool ok = false;
  std::string message;
  std::string line;  // "libero: reload: <message>", with room for the latency the swap appends
  Diagnostics errors;
  std::vector<TeamUpdate> teams;
  std::vector<RoleUpdate> roles;
  std::vector<Reloader::LuaSkill> luaSkills;  // every watched skill, ids as now loaded
  std::vector<std::string> restartKinds;      // Lua skills whose code changed: instances restart
  double buildSeconds = 0;
  std::chrono::steady_clock::time_point seen;
  std::unique_ptr<ReloadJob> job;  // released with the result
  WarmList warm;                   // what the swap touches of all the above (ok results)
};

// Always a result. Once applied, the worker releases it (docs/reload.md, "Threads").
std::unique_ptr<ReloadResult> rebuild(std::unique_ptr<ReloadJob> job);

// The files and node kinds of a program, for watching and for mapping Lua skill edits to roles.
void describe(const Program& program, const RoleDef& def, std::vector<std::string>& files,
              std::vector<std::string>& kinds);

}  // namespace libero
