// Conditions on the robot's and the game's state.
#include <libero/error.hpp>

#include "condition_skills.hpp"

#include <array>
#include <string_view>

namespace libero::skills {
namespace {

class Fallen final : public SyncSkill {
 public:
  explicit Fallen(NodeConfig& c) : SyncSkill(c) {}

 private:
  Status evaluate(TickContext& ctx) override { return fromBool(requireWorld(ctx, info()).fallen); }
};

class Penalized final : public SyncSkill {
 public:
  explicit Penalized(NodeConfig& c) : SyncSkill(c) {}

 private:
  Status evaluate(TickContext& ctx) override {
    return fromBool(requireWorld(ctx, info()).penalized);
  }
};

constexpr std::array<std::string_view, 5> kStateNames{"initial", "ready", "set", "playing",
                                                      "finished"};

// The game is in the named state. The name is compared as text each tick (no allocation); an
// unknown name fails the node with a did-you-mean error.
class GameStateIs final : public SyncSkill {
 public:
  explicit GameStateIs(NodeConfig& c) : SyncSkill(c), state_(c.input<std::string>("state")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const std::string& wanted = state_.get(ctx);
    for (std::size_t i = 0; i < kStateNames.size(); ++i)
      if (wanted == kStateNames[i]) return fromBool(static_cast<std::size_t>(w.gameState) == i);
    const std::string hint = didYouMean(wanted, {"initial", "ready", "set", "playing", "finished"});
    throw std::runtime_error("unknown game state '" + wanted +
                             "': expected initial, ready, set, playing or finished" +
                             (hint.empty() ? std::string() : " (" + hint + ")"));
  }
  Input<std::string> state_;
};

}  // namespace

void registerStateConditions(Registry& r) {
  r.addSkill<Fallen>(conditionManifest("Fallen", "The robot lies on the ground"));
  r.addSkill<Penalized>(conditionManifest("Penalized", "The robot is penalized"));
  r.addSkill<GameStateIs>(conditionManifest(
      "GameStateIs", "The game is in the named state",
      {choicePort("state", {kStateNames.begin(), kStateNames.end()}, "the game state")}));
}

}  // namespace libero::skills
