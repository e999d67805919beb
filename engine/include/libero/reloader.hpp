#pragma once
// Hot reload of edited files in a running match (docs/reload.md). A worker thread watches the
// files of every role (role file, the program's files), every team's tactics file and the Lua
// skill files given to watchLuaSkill; when one changed it rebuilds everything that uses it
// against private copies of the team's blackboard schema, parameter table and registry. The
// loop thread only swaps a complete, validated result in at a tick boundary (poll): the copies
// become the team's tables, robots keep the state of unchanged nodes. If anything failed nothing
// is swapped and every error is reported with file:line:col.
//
// Integration in a match loop:
//   Reloader reloader({&team0, &team1});
//   while (!match.finished()) { reloader.poll(std::cerr); match.cycle(); }
#include <libero/match.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

namespace libero {

class FileWatcher;
struct ReloadJob;
struct ReloadResult;

class Reloader {
 public:
  explicit Reloader(std::vector<TeamRuntime*> teams);
  ~Reloader();  // stops the worker
  Reloader(const Reloader&) = delete;
  Reloader& operator=(const Reloader&) = delete;

  // Seconds between two file checks by the worker (at least 1 ms); poll passes a change on.
  double interval = 0.2;

  // Also watches a Lua skill file (loadLuaSkill) registered in the registry of the teams: on
  // save its skill is rebuilt into a copy of the registry, every role using it rebuilt, and its
  // running instances restart with the new code. False with diagnostics if the file does not load.
  bool watchLuaSkill(const std::string& path, Diagnostics& diag);

  // Loop thread, between cycles; never blocks on a build. Swaps in a result the worker finished
  // (true when programs or tactics were replaced; errors go to `log` at once, the line that
  // says what was reloaded at the next poll: writing it is not the swap's cycle's work) and,
  // when the worker saw a file change, hands it what it needs to build.
  bool poll(std::ostream& log);
  // A finished result waits for the next poll, which swaps it in.
  bool pending() const { return ready_; }
  // The worker is building (or checking for check/reloadAll) a job it was handed.
  bool building() const {
    std::lock_guard lock(mutex_);
    return busy_;
  }
  // Checks now and waits for the build (tests, benchmarks), then swaps like poll; the log line
  // of its swap is written before it returns.
  bool check(std::ostream& log);
  // Rebuilds every role and tactics file now, changed or not, and waits (the control
  // channel's `reload`). `log` gets what poll writes (the swap's line, or the rejection and
  // every diagnostic); `message` is one line for the reply, with the diagnostics when rejected.
  bool reloadAll(std::string& message, std::ostream& log);

  struct Stats {
    std::size_t reloads = 0;        // successful swaps (one per changed file set)
    std::size_t rejected = 0;       // file sets that did not build (old programs kept)
    double lastBuildSeconds = 0;    // the worker's reading + building, of the last attempt
    double lastSwapSeconds = 0;     // the loop thread's part of the last swap
    double lastLatencySeconds = 0;  // change seen -> live, of the last swap
    std::size_t lastKeptNodes = 0;  // nodes whose state was carried over, summed over robots
  };
  const Stats& stats() const { return stats_; }
  const Diagnostics& lastErrors() const { return lastErrors_; }

  // The worker's view of one role, of one Lua skill file (guarded by mutex_).
  struct Role {
    TeamRuntime* team;
    std::string key;
    RoleDef def;
    std::vector<std::string> files;  // role file + the program's files
    std::vector<std::string> kinds;  // node kinds its program uses (for Lua skill edits)
  };
  struct LuaSkill {
    std::string path, id;
  };

 private:
  void run();  // the worker
  // Makes the worker's job. `waiting`: the caller waits for it (check, reloadAll) and wakes the
  // worker; poll's request answers a worker that is looking for it (see run()).
  bool request(bool all, bool waiting);
  void waitIdle();
  bool apply(std::ostream& log, std::string* message);
  void record(ReloadResult& applied);  // the worker: its own view after a swap
  void writeLog(std::ostream& log);    // the last swap's line, if not written yet

  std::vector<TeamRuntime*> teams_;
  Stats stats_;
  Diagnostics lastErrors_;
  std::string unwritten_;   // the last swap's log line, until the next poll writes it
  double intervalSet_ = 0;  // `interval` as last passed to the worker (interval_)

  mutable std::mutex mutex_;  // everything below, between the loop thread and the worker
  std::condition_variable wake_, done_;
  std::vector<Role> roles_;
  std::vector<LuaSkill> luaSkills_;
  // The registry each team's programs are built against: its own until a Lua skill is reloaded,
  // then the latest copy (kept alive by the programs built from it too).
  std::vector<std::shared_ptr<const Registry>> registries_;
  std::unique_ptr<ReloadJob> job_;
  std::unique_ptr<ReloadResult> result_;
  std::unique_ptr<ReloadResult> spent_;  // the last one applied, for the worker to release
  std::atomic<bool> ready_{false};
  bool busy_ = false, stop_ = false;
  bool asleep_ = false;              // the worker stopped looking for the job it wants
  std::atomic<bool> wanted_{false};  // the worker saw a change and wants a job from poll
  std::atomic<double> interval_;     // `interval`, as the loop thread last set it

  std::mutex watchMutex_;  // the watcher: the worker's, and watchLuaSkill's
  std::unique_ptr<FileWatcher> watcher_;
  std::thread worker_;
};

}  // namespace libero
