#pragma once
// Hot reload of edited files in a running match (docs/reload.md). Between cycles, `poll`
// checks the files of every role's program (Program::files()) and every role file; when one
// changed it rebuilds every role that uses it, and only if all of them build, replaces their
// programs (TeamRuntime::replaceProgram: robots keep the state of unchanged nodes). Otherwise
// the old programs keep running and every error is reported with file:line:col.
//
// Integration in a match loop:
//   Reloader reloader({&team0, &team1});
//   while (!match.finished()) { reloader.poll(std::cerr); match.cycle(); }
#include <libero/match.hpp>

#include <chrono>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace libero {

class FileWatcher;

class Reloader {
 public:
  explicit Reloader(std::vector<TeamRuntime*> teams);
  ~Reloader();

  // Seconds between two file checks (poll returns at once in between).
  double interval = 0.2;

  // Checks the files when `interval` has passed, rebuilds and swaps what changed. Call between
  // cycles. Returns true when at least one program was replaced. Errors go to `log`.
  bool poll(std::ostream& log);
  // Checks now, ignoring the interval.
  bool check(std::ostream& log);
  // Rebuilds every role now, changed or not (the control channel's `reload`).
  bool reloadAll(std::string& message);

  struct Stats {
    std::size_t reloads = 0;        // successful swaps (one per changed file set)
    std::size_t rejected = 0;       // file sets that did not build (old programs kept)
    double lastBuildSeconds = 0;    // reading + building + swapping, of the last attempt
    std::size_t lastKeptNodes = 0;  // nodes whose state was carried over, summed over robots
  };
  const Stats& stats() const { return stats_; }
  const Diagnostics& lastErrors() const { return lastErrors_; }

 private:
  struct Role {
    TeamRuntime* team;
    std::string key;
    RoleDef def;
    std::vector<std::string> files;  // role file + the program's files
  };
  void watchAll();
  bool rebuild(const std::vector<std::size_t>& roles, std::string& message);

  std::vector<TeamRuntime*> teams_;
  std::vector<Role> roles_;
  std::unique_ptr<FileWatcher> watcher_;
  std::chrono::steady_clock::time_point last_{};
  Stats stats_;
  Diagnostics lastErrors_;
};

}  // namespace libero
