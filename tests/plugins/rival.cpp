// A test plugin whose skill name clashes with the counter plugin's TestCounter.
#include <libero/plugin.hpp>

namespace {

class Nothing final : public libero::SyncSkill {
 public:
  using SyncSkill::SyncSkill;

 private:
  libero::Status evaluate(libero::TickContext&) override { return libero::Status::Success; }
};

void registerRivalSkills(libero::Registry& r) {
  r.addSkill<Nothing>(
      {"TestCounter", libero::NodeCategory::Action, "a clashing name", {}, {}, "", 0, 0});
  r.addSkill<Nothing>({"RivalOnly", libero::NodeCategory::Action, "a fine name", {}, {}, "", 0, 0});
}

}  // namespace

LIBERO_PLUGIN("rival", registerRivalSkills)
