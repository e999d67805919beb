// The smallest useful skill plugin: one synchronous skill that always succeeds.
#include <libero/plugin.hpp>

namespace {

class Hello final : public libero::SyncSkill {
 public:
  using SyncSkill::SyncSkill;

 private:
  libero::Status evaluate(libero::TickContext&) override { return libero::Status::Success; }
};

void registerHello(libero::Registry& r) {
  r.addSkill<Hello>(
      {"HelloInstalled", libero::NodeCategory::Action, "built out of tree", {}, {}, "", 0, 0});
}

}  // namespace

LIBERO_PLUGIN("hello", registerHello)
