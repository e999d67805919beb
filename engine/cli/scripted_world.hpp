#pragma once
// The world file of `libero tick`: blackboard values before the first tick and at given ticks.
//   rate: 30            # ticks per second (optional)
//   seed: 1             # the run's random seed (optional)
//   initial: {ball_seen: false, ball_distance: 3.0}
//   at:
//     5: {ball_seen: true}
//     20: {ball_distance: 0.3, ball_pos: [1.0, 0.5]}
// Keys the program does not declare become world entries; numbers are doubles, true/false
// bools, [x, y] vec2, [x, y, theta] pose2, anything else strings.
#include <libero/blackboard.hpp>
#include <libero/error.hpp>

#include <map>
#include <string>
#include <vector>

namespace libero::cli {

class ScriptedWorld {
 public:
  bool load(const std::string& path, BlackboardSchema& schema, Diagnostics& diag);
  // After the program was built: every value converts to its entry's type.
  bool check(const BlackboardSchema& schema, Diagnostics& diag);
  void apply(int tick, Blackboard& bb) const;
  double rate() const { return rate_; }
  std::uint64_t seed() const { return seed_; }

 private:
  struct Assignment {
    std::string key;
    std::string text;  // scalar text, or "x;y[;theta]" for lists
    SourceLocation where;
    SlotId slot = kNoSlot;
    Value value;
  };
  std::map<int, std::vector<Assignment>> at_;  // tick -1: initial
  double rate_ = 0;
  std::uint64_t seed_ = 1;
};

}  // namespace libero::cli
