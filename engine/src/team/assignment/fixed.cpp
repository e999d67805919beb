// `fixed`: every robot keeps the role the team file gives it (swaps only by command).
#include "team/assignment/options.hpp"

namespace libero {
namespace {

class FixedRule final : public AssignmentRule {
 public:
  std::string decide(const AssignmentInput& in) override { return in.role; }
};

const AssignmentRegistration reg{"fixed", [](const TeamDef& team, int, Diagnostics& diag) {
                                   assignment::Options check(team, diag, {});
                                   return std::make_unique<FixedRule>();
                                 }};

}  // namespace
}  // namespace libero
