#pragma once
// The control channel of a running match (docs/team.md): a Unix domain socket with a
// line-based text protocol. The server is polled between cycles, never on the tick path, and
// never blocks; MatchControl executes the commands on a Match.
#include <libero/match.hpp>

#include <functional>
#include <string>
#include <vector>

namespace libero {

class ControlServer {
 public:
  ControlServer() = default;
  ~ControlServer();
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // Listens on `path` (an existing socket file there is replaced). False with `error` set.
  bool open(const std::string& path, std::string& error);
  void close();
  const std::string& path() const { return path_; }
  // Accepts pending connections, reads what arrived, answers every complete line with
  // `handle(line)` (one reply line each). Never blocks.
  void poll(const std::function<std::string(const std::string& line)>& handle);

  // $XDG_RUNTIME_DIR/libero.sock, or /tmp/libero-<uid>.sock: the same for every process of a user.
  static std::string defaultPath();

 private:
  struct Client {
    int fd;
    std::string buffer;
  };
  int listen_ = -1;
  std::string path_;
  unsigned long long device_ = 0, inode_ = 0;  // of the socket file this server made
  std::vector<Client> clients_;
};

// Sends one command line to the server at `path` and returns its reply line (without the
// newline); false with `error` set when the server cannot be reached.
bool controlRequest(const std::string& path, const std::string& line, std::string& reply,
                    std::string& error, int timeoutMs = 2000);

// The commands: `role TEAM NUMBER ROLE`, `param TEAM NUMBER NAME VALUE`, `pause`, `step [N]`,
// `resume`, `reload`, `status`. Replies start with `ok` or `error`.
class MatchControl {
 public:
  explicit MatchControl(Match& match) : match_(match) {}
  // What `reload` does (e.g. Reloader::reloadNow); returns the reply text after "ok ".
  std::function<bool(std::string& message)> reload;

  std::string execute(const std::string& line);
  // Whether the loop may run the next cycle now: always when running, never when paused,
  // and once per `step` count when stepping. Call once before each cycle.
  bool runCycle();
  bool paused() const { return paused_; }

 private:
  TeamRuntime* team(const std::string& word, std::string& error);
  Match& match_;
  bool paused_ = false;
  long steps_ = 0;
  std::uint64_t cycles_ = 0;
};

}  // namespace libero
