#include "condition_skills.hpp"

namespace libero::skills {

NodeManifest conditionManifest(std::string id, std::string description, std::vector<PortSpec> ports,
                               std::vector<ParamSpec> params) {
  NodeManifest m;
  m.id = std::move(id);
  m.category = NodeCategory::Condition;
  m.description = std::move(description);
  m.ports = std::move(ports);
  m.params = std::move(params);
  return m;
}

void registerConditionSkills(Registry& r) {
  registerBallConditions(r);
  registerStateConditions(r);
  registerTeamConditions(r);
}

}  // namespace libero::skills
