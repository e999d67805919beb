#pragma once
// What `libero match` reports at the end: score, and per team possession, shots, kicks,
// passes, falls, penalties, and the time each role spent in each high-level state.
#include <libero/behavior.hpp>
#include <libero/platform.hpp>

#include <map>
#include <string>

namespace libero::cli {

// The behaviour's high-level state: the detail (state, intention) of the first running node
// below the root that has one, else the name of the running node two levels below the root.
std::string highLevelState(const Behavior& root);
// The deepest running leaf's name ("-" when nothing runs).
std::string activeSkill(const Behavior& root);

class MatchStats {
 public:
  // Once per cycle, after the platform stepped.
  void observe(const FieldView& view, double dt);
  void roleTime(int team, const std::string& role, const std::string& state, double dt);
  std::string report(const std::string& team0, const std::string& team1) const;

  struct Team {
    double possession = 0;  // seconds in possession
    int shots = 0, kicks = 0, passes = 0, falls = 0, penalties = 0, goals = 0;
  };
  const Team& team(int side) const { return teams_[side & 1]; }

 private:
  Team teams_[2];
  std::map<std::string, std::map<std::string, double>> roleStates_[2];  // role -> state -> seconds
  int lastKickTeam_ = -1, lastKickNumber_ = 0;
  bool kickPending_ = false;
  double lastTime_ = 0;
};

}  // namespace libero::cli
