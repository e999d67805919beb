// `libero ctl [--socket PATH] COMMAND...`: sends one command to a running match's control
// channel and prints the reply (docs/team.md, "Control channel"). Exit 1 on `error` replies.
#include <libero/control.hpp>

#include "command.hpp"

#include <iostream>

namespace libero::cli {
namespace {

int ctl(const std::string& socket, const std::vector<std::string>& words) {
  std::string line;
  for (const auto& w : words) line += (line.empty() ? "" : " ") + w;
  std::string reply, error;
  if (!controlRequest(socket.empty() ? ControlServer::defaultPath() : socket, line, reply, error)) {
    std::cerr << "libero ctl: " << error << "\n";
    return 2;
  }
  std::cout << reply << "\n";
  return reply.rfind("ok", 0) == 0 ? 0 : 1;
}

const CommandRegistration reg{
    {"ctl", "Send a command to a running match (role, param, pause, step, resume, reload, status)",
     [](CLI::App& sub) {
       auto socket = std::make_shared<std::string>();
       auto words = std::make_shared<std::vector<std::string>>();
       sub.add_option("--socket", *socket,
                      "control socket (default: $XDG_RUNTIME_DIR/libero.sock or "
                      "/tmp/libero-<uid>.sock, as `libero match --control` alone)");
       sub.add_option("command", *words,
                      "e.g. `role 0 3 striker`, `param 0 3 walk.max_speed 0.2`, `step 10`")
           ->required();
       sub.allow_extras(false);
       return [socket, words] { return ctl(*socket, *words); };
     }}};

}  // namespace
}  // namespace libero::cli
