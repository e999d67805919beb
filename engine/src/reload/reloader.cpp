#include <libero/loader.hpp>
#include <libero/reloader.hpp>

#include "reload/watcher.hpp"

#include <algorithm>
#include <map>

namespace libero {

Reloader::Reloader(std::vector<TeamRuntime*> teams)
    : teams_(std::move(teams)), watcher_(std::make_unique<FileWatcher>()) {
  for (TeamRuntime* t : teams_)
    for (const auto& [key, def] : t->def().roles) roles_.push_back({t, key, def, {}});
  watchAll();
  last_ = std::chrono::steady_clock::now();
}

Reloader::~Reloader() = default;

void Reloader::watchAll() {
  watcher_->clear();
  for (Role& r : roles_) {
    r.files.clear();
    if (!r.def.path.empty()) r.files.push_back(r.def.path);
    if (auto p = r.team->program(r.key))
      for (const auto& f : p->files()) r.files.push_back(f);
    else
      r.files.push_back(r.def.behavior);
    for (const auto& f : r.files) watcher_->add(f);
  }
}

bool Reloader::poll(std::ostream& log) {
  auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval) return false;
  return check(log);
}

bool Reloader::check(std::ostream& log) {
  last_ = std::chrono::steady_clock::now();
  const auto changed = watcher_->changed();
  if (changed.empty()) return false;
  // Every role that uses a changed file: all of them are rebuilt and swapped, or none.
  std::vector<std::size_t> affected;
  for (std::size_t i = 0; i < roles_.size(); ++i)
    for (const auto& f : roles_[i].files)
      if (std::find(changed.begin(), changed.end(), f) != changed.end()) {
        affected.push_back(i);
        break;
      }
  std::string message;
  bool ok = rebuild(affected, message);
  log << "libero: reload: " << message << "\n";
  if (!ok) log << lastErrors_.str();
  return ok;
}

bool Reloader::reloadAll(std::string& message) {
  std::vector<std::size_t> all(roles_.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  watcher_->changed();  // the new baseline: this reload covers any pending edit
  return rebuild(all, message);
}

bool Reloader::rebuild(const std::vector<std::size_t>& roles, std::string& message) {
  const auto start = std::chrono::steady_clock::now();
  lastErrors_ = {};
  std::map<std::size_t, RoleDef> defs;
  std::map<std::size_t, std::shared_ptr<const Program>> built;
  for (std::size_t i : roles) {
    Role& r = roles_[i];
    RoleDef def = r.def;
    if (!r.def.path.empty() && !loadRole(r.def.path, def, lastErrors_)) continue;
    def.name = r.def.name.empty() ? def.name : r.def.name;
    const std::size_t before = lastErrors_.size();
    auto docs = readDocuments({def.behavior}, lastErrors_);
    if (lastErrors_.size() != before) continue;
    auto p = buildProgram(r.team->registry(), r.team->schema(), r.team->params(), docs, def.main,
                          lastErrors_);
    if (p) built[i] = std::move(p);
    defs[i] = std::move(def);
  }
  std::string names;
  for (std::size_t i : roles) names += (names.empty() ? "" : ", ") + roles_[i].key;
  if (!lastErrors_.empty() || built.size() != roles.size()) {
    ++stats_.rejected;
    stats_.lastBuildSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    message =
        std::to_string(lastErrors_.size()) + " error(s); kept the running program of " + names;
    return false;
  }
  stats_.lastKeptNodes = 0;
  for (auto& [i, p] : built) {
    Role& r = roles_[i];
    r.def = defs[i];
    r.team->replaceProgram(r.key, p);
  }
  ++stats_.reloads;
  watchAll();  // includes may have changed
  stats_.lastBuildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  message = "reloaded " + names + " in " + std::to_string(stats_.lastBuildSeconds * 1000) + " ms";
  return true;
}

}  // namespace libero
