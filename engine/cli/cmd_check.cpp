// `libero check FILES...`: read every file and check every definition in it (whether its main
// tree reaches it or not), list every error, exit 1 if any.
#include <libero/check.hpp>
#include <libero/loader.hpp>

#include "cli/session.hpp"
#include "command.hpp"

#include <algorithm>
#include <iostream>
#include <tuple>
#include <vector>

namespace libero::cli {
namespace {

std::string counted(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// Every error, by file, line and column: the builder finds them in the order it compiles, which
// is not the file's (a duplicate is found after what it duplicates, a definition where it is
// called). Errors at one place keep their order.
std::string byPlace(const Diagnostics& diag) {
  std::vector<Diagnostic> items = diag.items();
  std::stable_sort(items.begin(), items.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.where.file.str(), a.where.line, a.where.column) <
           std::tie(b.where.file.str(), b.where.line, b.where.column);
  });
  std::string s;
  for (const auto& d : items) s += d.str() + "\n";
  return s;
}

// One file, with the skills of a fresh session: every error on stderr, the summary on stdout.
bool checkFile(const std::string& file, const std::string& main) {
  Session session;
  Diagnostics diag;
  const auto docs = readDocuments({file}, diag);
  CheckSummary summary;
  // A file that did not read whole is not built: what is missing would be reported as unknown.
  if (diag.empty())
    summary = checkDefinitions(session.registry, session.schema, session.params, docs, {file}, main,
                               diag);
  if (!diag.empty()) {
    std::cerr << byPlace(diag);
    std::cout << file << ": " << counted(diag.size(), "error") << "\n";
    return false;
  }
  std::cout << file << ": ok ("
            << (summary.main.empty() ? "no main"
                                     : summary.main + ", " + counted(summary.mainNodes, "node"))
            << "; " << counted(summary.definitions, "definition") << ")\n";
  return true;
}

int check(const std::vector<std::string>& files, const std::string& main) {
  int failed = 0;
  for (const auto& file : files)
    if (!checkFile(file, main)) ++failed;
  return failed ? 1 : 0;
}

const CommandRegistration reg{
    {"check", "Validate trees, state machines and arbitrators; list every error",
     [](CLI::App& sub) {
       auto files = std::make_shared<std::vector<std::string>>();
       auto main = std::make_shared<std::string>();
       sub.add_option("files", *files, "XML or YAML files")->required();
       sub.add_option("--main", *main,
                      "the definition to build as the main behaviour (default: the file's main "
                      "tree); the others are checked too");
       return [files, main] { return check(*files, *main); };
     }}};

}  // namespace
}  // namespace libero::cli
