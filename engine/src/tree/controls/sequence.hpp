#pragma once
#include <libero/behavior.hpp>

namespace libero {

class Sequence final : public Behavior {
 public:
  explicit Sequence(NodeConfig& config);
  bool adoptState(Behavior& previous) override;

 private:
  Status onTick(TickContext& ctx) override;
  void onHalt(TickContext& ctx) override;
  std::size_t index_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace libero
