// Team files: every mistake of the file at once, each once, and none that only follows from
// another.
#include <libero/match.hpp>
#include <libero/roles.hpp>

#include "support/fixtures.hpp"
#include "unit/reload/reload_files.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace libero;
using namespace libero::test;

namespace {

const char* kTree =
    R"(<root main_tree_to_execute="M"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>)";

std::size_t count(const Diagnostics& diag, const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(diag.items().begin(), diag.items().end(),
                    [&](const Diagnostic& d) { return d.str().find(text) != std::string::npos; }));
}

}  // namespace

TEST_CASE("a team file reports a missing role file, an option typo and an unknown role at once",
          "[team][files]") {
  ReloadFiles files;
  files.write("tree.xml", kTree);
  files.write("striker.yaml", "role: Striker\nbehavior: tree.xml\n");
  const std::string path = files.write("team.yaml",
                                       "team: T\n"
                                       "roles: {striker: striker.yaml, defender: defendr.yaml}\n"
                                       "assignment: {rule: dynamic_striker, kep: goalkeeper}\n"
                                       "robots:\n"
                                       "  - {number: 1, role: striker}\n"
                                       "  - {number: 2, role: defender}\n"
                                       "  - {number: 3, role: strikr}\n");
  TeamDef team;
  Diagnostics diag;
  CHECK_FALSE(loadTeam(path, team, diag));
  INFO(diag.str());
  CHECK(count(diag, path + ":2:42: error: role file 'defendr.yaml' does not exist") == 1);
  CHECK(count(diag, path + ":7:23: error: unknown role 'strikr' (did you mean 'striker'?)") == 1);
  CHECK(count(diag, "unknown option 'kep' of assignment rule 'dynamic_striker'") == 1);
  // The robot playing the role whose file is missing is not reported again.
  CHECK(count(diag, "unknown role 'defender'") == 0);
  CHECK(diag.size() == 3);
}

TEST_CASE("a mistake in the assignment options is reported once, not once per robot",
          "[team][files]") {
  Fixture f;
  ReloadFiles files;
  TeamDef def;
  def.name = "T";
  RoleDef striker;
  striker.name = "striker";
  striker.behavior = files.write("tree.xml", kTree);
  def.roles["striker"] = striker;
  def.assignment = "dynamic_striker";
  def.assignmentOptions["kep"] = "goalkeeper";
  for (int n = 1; n <= 3; ++n) def.robots.push_back({n, "striker", {}});
  TeamRuntime team(0, def, f.registry);
  Diagnostics diag;
  CHECK_FALSE(team.build(diag));
  INFO(diag.str());
  CHECK(count(diag, "unknown option 'kep'") == 1);
}

TEST_CASE("a role's main behaviour that is not defined is reported at the role file's main:",
          "[team][files]") {
  Fixture f;
  ReloadFiles files;
  files.write("tree.xml", kTree);
  const std::string path =
      files.write("striker.yaml", "role: Striker\nbehavior: tree.xml\nmain: N\n");
  TeamDef def;
  def.name = "T";
  Diagnostics diag;
  REQUIRE(loadRole(path, def.roles["striker"], diag));
  def.robots.push_back({1, "striker", {}});
  TeamRuntime team(0, def, f.registry);
  CHECK_FALSE(team.build(diag));
  CHECK(diag.str() ==
        path + ":3:7: error: main behaviour 'N' is not defined (did you mean 'M'?)\n");
}

// Inputs a fuzzer found, each of which threw out of loadRole or loadTeam.
TEST_CASE("role and team files of the wrong shape are errors, never exceptions", "[team][files]") {
  ReloadFiles files;
  RoleDef role;
  Diagnostics keys;
  CHECK_FALSE(loadRole(files.write("keys.yaml", "? [a]\n: 1\n"), role, keys));
  CHECK(keys.str().find("1:3: error: a key must be a name") != std::string::npos);
  TeamDef team;
  Diagnostics folder;
  CHECK_FALSE(
      loadTeam(files.write("dir.yaml", "team: T\nroles: {a: .}\nrobots: [{number: 1, role: a}]\n"),
               team, folder));
  CHECK(folder.str().find("role file '.' does not exist") != std::string::npos);
  Diagnostics tooLong;
  CHECK_NOTHROW(loadTeam(files.write("long.yaml", "team: T\nroles: {a: " + std::string(300, 'A') +
                                                      ".yaml}\nrobots: [{number: 1, role: a}]\n"),
                         team, tooLong));
  CHECK(tooLong.str().find("does not exist") != std::string::npos);
  Diagnostics option;
  CHECK_FALSE(loadTeam(files.write("option.yaml",
                                   "team: T\nassignment: {rule: [fixed]}\nrobots: [{number: 1, "
                                   "role: a}]\n"),
                       team, option));
  CHECK(option.str().find("'rule' must be a single value") != std::string::npos);
  CHECK_FALSE(loadRole((files.dir / "missing.yaml").string(), role, keys));
}
