// The loop thread's half of hot reload and the worker thread (docs/reload.md, "Threads").
#include <libero/reloader.hpp>

#include "reload/rebuild.hpp"
#include "reload/watcher.hpp"
#include "script/lua_skill_module.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <sstream>
#include <string_view>

namespace libero {

Reloader::Reloader(std::vector<TeamRuntime*> teams)
    : teams_(std::move(teams)), watcher_(std::make_unique<FileWatcher>()) {
  for (TeamRuntime* t : teams_) {
    // Not owned: the team's own registry, until a Lua skill reload makes a copy.
    registries_.emplace_back(std::shared_ptr<const Registry>(), &t->registry());
    if (!t->def().tactics.empty()) watcher_->add(t->def().tactics);
    for (const auto& [key, def] : t->def().roles) {
      Role r{t, key, def, {}, {}};
      if (auto p = t->program(key))
        describe(*p, def, r.files, r.kinds);
      else
        r.files = {def.path, def.behavior};
      for (const auto& f : r.files)
        if (!f.empty()) watcher_->add(f);
      roles_.push_back(std::move(r));
    }
  }
  interval_ = intervalSet_ = interval;
  worker_ = std::thread([this] { run(); });
}

Reloader::~Reloader() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

bool Reloader::watchLuaSkill(const std::string& path, Diagnostics& diag) {
  auto module = script::loadLuaSkillModule(path, ScriptLimits{}, diag);
  if (!module) return false;
  {
    std::lock_guard lock(mutex_);
    luaSkills_.push_back({path, module->manifest.id});
  }
  std::lock_guard lock(watchMutex_);
  watcher_->add(path);
  return true;
}

// The worker: checks the files every `interval` on its own (so that the loop thread never wakes
// it: waking a sleeping thread cost the loop thread 8-25 us of CPU time in the cycle that did,
// measured), and when one changed asks the loop thread, through wanted_, for a job: a snapshot
// of the robots' programs and lineages, which only the loop thread may read. It looks for the
// job every kLookEvery for kLookFor (a slow loop's cycle or two) and then sleeps until woken.
// It builds the job; the result waits in result_ for the loop thread. It never touches a team's
// tables, programs or robots, only its copies.
void Reloader::run() {
  using namespace std::chrono;
  constexpr auto kLookEvery = microseconds(500);
  constexpr auto kLookFor = milliseconds(200);
  constexpr auto kSlice = milliseconds(100);  // a changed interval takes effect within it
  const auto asked = [&] { return stop_ || job_ != nullptr; };
  std::vector<std::string> seen;  // changed files the job asked for will build
  auto lastCheck = steady_clock::now(), seenAt = lastCheck;
  std::unique_lock lock(mutex_);
  // The last swap's leftovers (old programs, fresh nodes it did not use) are released here, after
  // the worker's view of the roles became what it swapped in: before any job is built.
  const auto releaseSpent = [&] {
    if (std::unique_ptr<ReloadResult> spent = std::move(spent_)) {
      record(*spent);
      lock.unlock();
      spent.reset();  // not under the mutex: it may hold a whole program
      lock.lock();
    }
  };
  for (;;) {
    const auto every = duration_cast<steady_clock::duration>(
        duration<double>(std::clamp(interval_.load(), 0.001, 3600.0)));
    wake_.wait_until(lock, std::min(lastCheck + every, steady_clock::now() + kSlice), asked);
    if (stop_) return;
    releaseSpent();
    if (!job_) {
      if (steady_clock::now() - lastCheck < every) continue;
      lock.unlock();
      {
        std::lock_guard w(watchMutex_);
        seen = watcher_->changed();
      }
      lastCheck = seenAt = steady_clock::now();
      lock.lock();
      if (seen.empty()) continue;
      wanted_ = true;
      for (const auto end = steady_clock::now() + kLookFor; !asked() && steady_clock::now() < end;)
        wake_.wait_for(lock, kLookEvery, asked);
      asleep_ = !asked();
      wake_.wait(lock, asked);
      asleep_ = false;
      if (stop_) return;
      releaseSpent();  // a result swapped in while the worker waited for this job
    }
    std::unique_ptr<ReloadJob> job = std::move(job_);
    lock.unlock();
    {
      std::lock_guard w(watchMutex_);
      job->changed = watcher_->changed();
    }
    lastCheck = steady_clock::now();
    job->seen = seen.empty() ? lastCheck : seenAt;  // when the change was first seen
    for (std::string& f : seen)
      if (std::find(job->changed.begin(), job->changed.end(), f) == job->changed.end())
        job->changed.push_back(std::move(f));
    seen.clear();
    lock.lock();
    std::unique_ptr<ReloadResult> result;
    if (!job->all && job->changed.empty()) {
      result = std::make_unique<ReloadResult>();  // released by the worker, like any job
      result->nothing = true;
      result->job = std::move(job);
    } else {
      // The snapshot: only apply() writes these, and it cannot run while a job is in flight.
      job->teams = teams_;
      job->roles = roles_;
      job->luaSkills = luaSkills_;
      job->registries = registries_;
      for (TeamRuntime* t : teams_) {
        job->schemas.push_back(std::make_shared<BlackboardSchema>(t->schema()));
        job->params.push_back(std::make_shared<ParamTable>(t->params()));
      }
      lock.unlock();
      try {
        result = rebuild(std::move(job));
      } catch (const std::exception& e) {
        // A node factory or a loader threw: the edit is rejected like any invalid one, the match
        // keeps running its programs (an exception leaving this thread would end the process).
        result = std::make_unique<ReloadResult>();
        result->message =
            std::string("rebuild failed: ") + e.what() + "; kept the running programs";
      }
      if (result->ok) {
        std::lock_guard w(watchMutex_);  // includes may have changed
        for (const auto& ru : result->roles)
          for (const auto& f : ru.files) watcher_->add(f);
      }
      lock.lock();
      // This thread's view of the roles the swap names, last written here (record).
      if (result->ok)
        for (const auto& ru : result->roles) result->warm.object(&roles_[ru.role]);
    }
    result_ = std::move(result);
    busy_ = false;
    ready_ = true;
    done_.notify_all();
    // The next check an interval after this one's end: not in the cycle that swaps this result.
    lastCheck = steady_clock::now();
  }
}

// What the worker builds from (role definitions and files, registries, Lua skill ids) becomes
// what the applied result built, when the worker next wakes: nothing of it is the
// robots', so the swap does not spend the loop thread's time on it. Swaps: what they held is
// released with the result.
void Reloader::record(ReloadResult& applied) {
  if (applied.nothing || !applied.ok) return;  // apply swapped nothing in
  for (TeamUpdate& u : applied.teams) std::swap(registries_[u.team], u.registry);
  for (RoleUpdate& ru : applied.roles) {
    Role& role = roles_[ru.role];
    std::swap(role.def, ru.def);
    std::swap(role.files, ru.files);
    std::swap(role.kinds, ru.kinds);
  }
  std::swap(luaSkills_, applied.luaSkills);
}

bool Reloader::request(bool all, bool waiting) {
  std::lock_guard lock(mutex_);
  if (busy_ || ready_) return false;
  wanted_ = false;
  job_ = std::make_unique<ReloadJob>();
  job_->all = all;
  for (const Role& r : roles_) {  // robots and programs: read here, on the thread that changes them
    job_->running.push_back(r.team->program(r.key));
    // One edit for each robot of the role, of its instance, and one for each other robot of
    // the team, of a fresh instance: a robot that takes the role before the swap (a role swap
    // makes a fresh instance) then has one too, and does not rebuild its instance at the swap.
    auto& lineages = job_->lineages.emplace_back();
    for (const TeamRobot& robot : r.team->robots())
      lineages.push_back(robot.role == r.key ? robot.agent->lineage() : freshLineage());
    job_->players.push_back(lineages.size());
  }
  busy_ = true;
  if (waiting || asleep_) wake_.notify_one();  // else the worker is looking for the job
  return true;
}

void Reloader::waitIdle() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return !busy_; });
}

bool Reloader::poll(std::ostream& log) {
  writeLog(log);                                   // the last swap's line
  if (ready_ && apply(log, nullptr)) return true;  // the swap is this cycle's work
  if (interval != intervalSet_) interval_ = intervalSet_ = interval;  // a line the worker reads
  if (wanted_) request(false, false);  // the worker saw a change: the job it needs
  return false;
}

bool Reloader::check(std::ostream& log) {
  waitIdle();
  writeLog(log);
  const bool pending = ready_ && apply(log, nullptr);  // a build poll() started
  writeLog(log);
  request(false, true);
  waitIdle();
  const bool now = ready_ && apply(log, nullptr);
  writeLog(log);
  return pending || now;
}

bool Reloader::reloadAll(std::string& message, std::ostream& log) {
  waitIdle();
  if (ready_) apply(log, nullptr);
  writeLog(log);
  request(true, true);
  waitIdle();
  const bool swapped = apply(log, &message);
  writeLog(log);
  // The reply is one line: a rejection names every problem there too, so that whoever asked
  // sees them without the match's output.
  if (!swapped) {
    for (std::size_t i = 0; i < lastErrors_.items().size(); ++i)
      message += (i == 0 ? ": " : "; ") + lastErrors_.items()[i].str();
    std::replace(message.begin(), message.end(), '\n', ' ');  // a quoted name may hold one
  }
  return swapped;
}

void Reloader::writeLog(std::ostream& log) {
  if (unwritten_.empty()) return;
  log.write(unwritten_.data(), static_cast<std::streamsize>(unwritten_.size()));
  unwritten_.clear();  // keeps its room, for the next swap to hand to the worker
}

// The tick boundary: the copies become the team's tables (they only gained entries, so every
// id in use stays valid), then each robot of a rebuilt role adopts the new program.
bool Reloader::apply(std::ostream& log, std::string* message) {
  const auto start = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  // Released by the worker at its next job (or with the reloader): a result may hold the last
  // reference to an old program, and fresh nodes the swap did not use.
  spent_ = std::move(result_);
  ReloadResult* r = spent_.get();
  // The lines the worker wrote that the swap reads, asked for all at once: their transfers from
  // the other core overlap instead of waiting one after the other (docs/reload.md, "The swap").
  r->warm.prefetch();
  ready_ = false;
  if (r->nothing) {
    if (message) *message = "nothing to reload";
    return false;
  }
  std::swap(lastErrors_, r->errors);
  if (!r->ok) {
    ++stats_.rejected;
    stats_.lastBuildSeconds = r->buildSeconds;
    log << "libero: reload: " << r->message << "\n" << lastErrors_.str();
    if (message) *message = r->message;
    return false;
  }
  stats_.lastKeptNodes = 0;
  for (TeamUpdate& u : r->teams) {
    TeamRuntime& team = *r->job->teams[u.team];
    if (u.schemaGrows) team.schema().extend(*u.schema, u.schemaChanged);  // only gained entries
    if (u.paramsGrow) team.params().extend(*u.params);
    if (u.tactics) team.replaceTactics(u.tactics);
  }
  for (RoleUpdate& ru : r->roles) {
    const Role& role = roles_[ru.role];
    // ru.program comes back as the previous program, released with the result.
    stats_.lastKeptNodes +=
        role.team->replaceProgram(role.key, ru.program, r->restartKinds, &ru.prepared);
    if (ru.paramsChanged) role.team->replaceRoleParams(role.key, ru.def.params);
  }
  ++stats_.reloads;
  const auto end = std::chrono::steady_clock::now();
  stats_.lastBuildSeconds = r->buildSeconds;
  stats_.lastSwapSeconds = std::chrono::duration<double>(end - start).count();
  stats_.lastLatencySeconds = std::chrono::duration<double>(end - r->seen).count();
  // Formatted into room the worker reserved. Integer digits: a double's to_chars reads tables
  // the loop thread never has in its cache (1-3 us measured at the swap).
  const auto us = static_cast<std::uint64_t>(stats_.lastLatencySeconds * 1e6 + 0.5);
  char latency[40] = " in ";
  char* last = std::to_chars(latency + 4, latency + 24, us / 1000).ptr;
  *last++ = '.';
  for (std::uint64_t d = 100; d > 0; d /= 10) *last++ = static_cast<char>('0' + us / d % 10);
  last = std::copy_n(" ms", 3, last);
  const std::string_view in(latency, static_cast<std::size_t>(last - latency));
  r->line.append(in).push_back('\n');
  // Written by the next poll, a cycle later: the programs are live now, and writing to the
  // stream here (its code and buffer cold on the loop thread) was 1-1.3 us of the swap,
  // measured. The buffer it replaces goes with the result, released by the worker.
  std::swap(unwritten_, r->line);
  if (message) *message = r->message + std::string(in);
  return true;
}

}  // namespace libero
