// A test plugin whose registration throws after adding one skill: nothing may be registered.
#include <libero/plugin.hpp>

#include <stdexcept>

namespace {

class Nothing final : public libero::SyncSkill {
 public:
  using SyncSkill::SyncSkill;

 private:
  libero::Status evaluate(libero::TickContext&) override { return libero::Status::Success; }
};

void registerThrowerSkills(libero::Registry& r) {
  r.addSkill<Nothing>({"ThrowerFirst",
                       libero::NodeCategory::Action,
                       "registered before the throw",
                       {},
                       {},
                       "",
                       0,
                       0});
  throw std::runtime_error("calibration file missing");
}

}  // namespace

LIBERO_PLUGIN("thrower", registerThrowerSkills)
