// `libero check FILES...`: read and build every file, list every error, exit 1 if any.
#include <libero/loader.hpp>
#include <libero/program.hpp>

#include "cli/session.hpp"
#include "command.hpp"

#include <iostream>

namespace libero::cli {
namespace {

int check(const std::vector<std::string>& files, const std::string& main) {
  int failed = 0;
  for (const auto& file : files) {
    Session session;
    Diagnostics diag;
    auto program = session.build({file}, main, diag);
    if (!program) {
      std::cerr << diag.str();
      std::cout << file << ": " << diag.size() << " error" << (diag.size() == 1 ? "" : "s") << "\n";
      ++failed;
    } else {
      std::cout << file << ": ok (" << program->mainId() << ", " << program->nodes().size() << " nodes)\n";
    }
  }
  return failed ? 1 : 0;
}

const CommandRegistration reg{{"check", "Validate trees, state machines and arbitrators; list every error",
                               [](CLI::App& sub) {
                                 auto files = std::make_shared<std::vector<std::string>>();
                                 auto main = std::make_shared<std::string>();
                                 sub.add_option("files", *files, "XML or YAML files")->required();
                                 sub.add_option("--main", *main, "the definition to build (default: the file's main tree)");
                                 return [files, main] { return check(*files, *main); };
                               }}};

}  // namespace
}  // namespace libero::cli
