#pragma once
// Role files and team files (docs/roles.md).
//
// A role binds a root behaviour and its parameters to a player:
//   role: Striker
//   behavior: ../trees/striker.xml   # XML or YAML file (its includes follow)
//   main: Striker                    # definition to run; default: the file's main tree
//   params: {striker.shoot_distance: 2.5}
//
// A team lists its robots, their initial roles and the assignment rule:
//   team: Libero
//   roles: {striker: striker.yaml, defender: defender.yaml, goalkeeper: goalkeeper.yaml}
//   tactics: tactics.yaml            # director and tuners (optional)
//   assignment: dynamic_striker      # fixed | dynamic_striker | captain | zones
//   robots:
//     - {number: 1, role: goalkeeper}
//     - {number: 2, role: defender}
//     - {number: 3, role: striker}
#include <libero/error.hpp>
#include <libero/types.hpp>

#include <map>
#include <string>
#include <vector>

namespace libero {

struct RoleDef {
  std::string name;
  std::string path;      // the role file
  std::string behavior;  // the behaviour file, resolved against the role file's folder
  std::string main;
  SourceLocation mainWhere;  // the `main:` value; line 0 without one
  struct Setting {
    std::string value;
    SourceLocation where;
  };
  std::map<std::string, Setting> params;  // validated against the parameter table when applied
  SourceLocation where;
};

struct TeamDef {
  std::string name;
  std::string path;
  std::map<std::string, RoleDef> roles;  // by role key (as used in robots[].role)
  std::string tactics;                   // resolved path or empty
  std::string assignment = "fixed";
  SourceLocation assignmentWhere;
  std::map<std::string, std::string> assignmentOptions;
  struct Robot {
    int number = 1;
    std::string role;
    SourceLocation where;
  };
  std::vector<Robot> robots;
};

bool loadRole(const std::string& path, RoleDef& out, Diagnostics& diag);
bool loadTeam(const std::string& path, TeamDef& out, Diagnostics& diag);

}  // namespace libero
