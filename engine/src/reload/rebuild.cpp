#include "reload/rebuild.hpp"

#include "reload/adopt.hpp"
#include "reload/edit.hpp"

#include "script/lua_skill.hpp"

#include <libero/loader.hpp>
#include <libero/tactics.hpp>

#include <algorithm>

namespace libero {

namespace {

bool contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// Keeps what a built object points into (the parameter table copy, the registry copy) alive as
// long as the object: the aliasing shared_ptr owns the holder, points at the object.
template <class T>
std::shared_ptr<const T> holding(std::shared_ptr<const T> object,
                                 std::shared_ptr<ParamTable> params,
                                 std::shared_ptr<const Registry> registry) {
  struct Holder {
    std::shared_ptr<ParamTable> params;
    std::shared_ptr<const Registry> registry;
    std::shared_ptr<const T> object;  // destroyed first
  };
  auto h =
      std::make_shared<Holder>(Holder{std::move(params), std::move(registry), std::move(object)});
  return std::shared_ptr<const T>(h, h->object.get());
}

// A copy of `base` whose reloaded Lua skills come from their files again (a new Lua state
// each): the running programs keep the old registry and the old skill code.
std::shared_ptr<const Registry> reloadSkills(const Registry& base,
                                             const std::vector<Reloader::LuaSkill>& changed,
                                             std::vector<Reloader::LuaSkill>& ids,
                                             Diagnostics& diag) {
  auto fresh = std::make_shared<Registry>();
  for (const auto& [id, kind] : base.kinds()) {
    bool replaced = false;
    for (const auto& s : changed) replaced = replaced || s.id == id;
    if (!replaced) fresh->add(kind);
  }
  for (const auto& s : changed) {
    const std::vector<std::string> had = fresh->ids();
    if (!loadLuaSkill(s.path, *fresh, diag)) {
      fresh->add(*base.find(s.id));  // rejected anyway; spares the trees "unknown node" errors
      continue;
    }
    for (const std::string& id : fresh->ids())  // the file may have renamed its skill
      if (!contains(had, id))
        for (auto& known : ids)
          if (known.path == s.path) known.id = id;
  }
  return fresh;
}

// A role's `params:` as a robot would take them: every name known to `params`, every value of
// its type and in its range.
void roleParamsCheck(const RoleDef& role, const ParamTable& params, const Tactics* tactics,
                     Diagnostics& diag) {
  std::map<std::string, ParamText> values;
  for (const auto& [name, setting] : role.params) values[name] = {setting.value, setting.where};
  ParameterComposer check(params, tactics);
  check.setRoleLayer(values, diag);
}

bool sameParams(const RoleDef& a, const RoleDef& b) {
  return std::equal(a.params.begin(), a.params.end(), b.params.begin(), b.params.end(),
                    [](const auto& x, const auto& y) {
                      return x.first == y.first && x.second.value == y.second.value;
                    });
}

// Every robot's swap of role `i` made ahead: an edit of its running instance (robots whose
// instances have the same lineage share the edited lineage).
void prepare(const ReloadJob& job, std::size_t i, const std::shared_ptr<const Program>& program,
             const std::vector<std::string>& restartKinds, std::vector<PreparedInstance>& out) {
  const std::shared_ptr<const Program>& from = job.running[i];
  const std::shared_ptr<const EditPlan> plan = planEdit(*from, *program, restartKinds);
  std::vector<std::pair<const ProgramLineage*, std::shared_ptr<const ProgramLineage>>> edited;
  for (std::size_t k = 0; k < job.players[i]; ++k) {
    PreparedInstance& p = out.emplace_back();
    p.from = from.get();
    const std::shared_ptr<const ProgramLineage>& before = job.lineages[i][k];
    if (plan) p.edit = prepareEdit(plan, *program);
    if (!p.edit) continue;  // the swap matches the whole new instance by path
    p.program = program;
    p.fromLineage = before;
    auto same = std::find_if(edited.begin(), edited.end(),
                             [&](const auto& e) { return e.first == before.get(); });
    if (same == edited.end())
      same = edited.insert(edited.end(), {before.get(), editedLineage(*plan, from, *before)});
    p.lineage = same->second;
  }
}

// Every line of `r` the swap reads or writes (Reloader::apply, TeamRuntime::replaceProgram,
// Agent::reloadProgram, applyEdit), listed once the result is complete and nothing moves.
void warm(ReloadResult& r) {
  WarmList& w = r.warm;
  w.object(&r);
  w.items(r.teams);
  for (const TeamUpdate& u : r.teams) {
    w.object(u.schema.get());
    w.object(u.params.get());
    w.items(u.schemaChanged);
  }
  w.object(r.job.get());
  w.items(r.job->teams);
  w.items(r.roles);
  w.add(r.line.data(), r.line.capacity());
  // The edits last: a big one may fill the list (WarmList::kMaxLines), and what the swap itself
  // reads must not be what is left out.
  const EditPlan* plan = nullptr;
  for (const RoleUpdate& ru : r.roles) {
    w.items(ru.prepared);
    for (const PreparedInstance& p : ru.prepared) {
      if (!p.edit) continue;
      if (p.edit->plan.get() != plan) warmPlan(*p.edit->plan, *r.job->running[ru.role], w);
      plan = p.edit->plan.get();
      warmEdit(*p.edit, w);
    }
  }
}

}  // namespace

void describe(const Program& program, const RoleDef& def, std::vector<std::string>& files,
              std::vector<std::string>& kinds) {
  files.clear();
  kinds.clear();
  if (!def.path.empty()) files.push_back(def.path);
  for (const auto& f : program.files()) files.push_back(f);
  for (const NodeInfo* n : program.nodes())
    if (!contains(kinds, n->id())) kinds.emplace_back(n->id());
}

std::unique_ptr<ReloadResult> rebuild(std::unique_ptr<ReloadJob> job) {
  const auto start = std::chrono::steady_clock::now();
  auto r = std::make_unique<ReloadResult>();
  r->seen = job->seen;
  r->luaSkills = job->luaSkills;
  std::vector<Reloader::LuaSkill> skills;  // the changed ones
  for (const auto& s : job->luaSkills)
    if (job->all || contains(job->changed, s.path)) skills.push_back(s);
  for (const auto& s : skills) r->restartKinds.push_back(s.id);

  std::vector<std::string> names;
  for (std::size_t t = 0; t < job->teams.size(); ++t) {
    const TeamRuntime& team = *job->teams[t];
    TeamUpdate u{t, job->schemas[t], job->params[t], job->registries[t], nullptr, {}};
    bool touched = false;
    std::vector<Reloader::LuaSkill> here;
    for (const auto& s : skills)
      if (u.registry->find(s.id)) here.push_back(s);
    if (!here.empty()) {
      u.registry = reloadSkills(*u.registry, here, r->luaSkills, r->errors);
      for (const auto& s : here) names.push_back("skill " + s.id);
      touched = true;
    }
    // Tactics first: their parameters are what the trees read.
    const std::string& tactics = team.def().tactics;
    const Tactics* tacticsNow = team.tactics();  // what the roles' params are checked against
    bool tacticsLoaded = false;
    if (!tactics.empty() && (job->all || contains(job->changed, tactics))) {
      std::shared_ptr<const Tactics> loaded =
          Tactics::load(tactics, *u.schema, *u.params, r->errors);
      if (loaded) {
        tacticsNow = loaded.get();
        tacticsLoaded = true;
        u.tactics = holding(std::move(loaded), u.params, nullptr);
      }
      names.push_back("tactics of " + team.def().name);
      touched = true;
    }
    // The role definitions the team will have: each role file re-read if it is part of the job.
    std::map<std::string, const RoleDef*> defs;
    for (const auto& [key, def] : team.def().roles) defs[key] = &def;
    std::vector<std::string> newParams;  // roles whose params a re-read role file changed
    for (std::size_t i = 0; i < job->roles.size(); ++i) {
      const Reloader::Role& role = job->roles[i];
      if (role.team != &team) continue;
      bool uses = job->all;
      for (const auto& f : role.files) uses = uses || contains(job->changed, f);
      for (const auto& s : here) uses = uses || contains(role.kinds, s.id);
      if (!uses) continue;
      touched = true;
      names.push_back(role.key);
      RoleUpdate ru;
      ru.role = i;
      ru.def = role.def;
      if (!role.def.path.empty()) {
        // Read afresh, not over the old definition: a setting the file no longer has is gone.
        RoleDef reread;
        if (!loadRole(role.def.path, reread, r->errors)) continue;
        if (!role.def.name.empty()) reread.name = role.def.name;
        ru.def = std::move(reread);
        ru.paramsChanged = !sameParams(role.def, ru.def);
        if (ru.paramsChanged) newParams.push_back(role.key);
      }
      const std::size_t before = r->errors.size();
      auto docs = readDocuments({ru.def.behavior}, r->errors);
      if (r->errors.size() != before) continue;
      auto p = buildProgram(*u.registry, *u.schema, *u.params, docs, ru.def.main, ru.def.mainWhere,
                            r->errors);
      if (!p) continue;
      describe(*p, ru.def, ru.files, ru.kinds);
      ru.program = holding(std::move(p), u.params, u.registry);
      if (job->running[i]) prepare(*job, i, ru.program, r->restartKinds, ru.prepared);
      r->roles.push_back(std::move(ru));
    }
    for (const RoleUpdate& ru : r->roles)
      if (job->roles[ru.role].team == &team) defs[job->roles[ru.role].key] = &ru.def;
    // After the builds, which may declare parameters the new params set. New tactics may
    // change what every role's params may be; otherwise only changed params need a look.
    for (const auto& [key, def] : defs)
      if (tacticsLoaded || contains(newParams, key))
        roleParamsCheck(*def, *u.params, tacticsNow, r->errors);
    if (!touched) continue;
    // The loop thread writes the team's schema only in apply, never while a job runs.
    u.schemaChanged = job->teams[t]->schema().changedIn(*u.schema);
    u.schemaGrows = !u.schemaChanged.empty() || u.schema->size() > job->teams[t]->schema().size();
    u.paramsGrow = u.params->size() > job->teams[t]->params().size();
    r->teams.push_back(std::move(u));
  }
  // Each problem once: a file several roles read (an include) reports its mistakes in each build.
  Diagnostics errors;
  errors.appendOnce(r->errors);
  r->errors = std::move(errors);
  r->job = std::move(job);
  r->nothing = r->teams.empty();
  if (r->nothing) return r;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  r->ok = r->errors.empty();
  r->message =
      r->ok ? "reloaded " + list
            : std::to_string(r->errors.size()) + " error(s); kept the running program of " + list;
  r->line = "libero: reload: " + r->message;
  r->line.reserve(r->line.size() + 32);
  if (r->ok) warm(*r);
  r->buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace libero
