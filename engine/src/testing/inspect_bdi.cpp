#include "bdi/arbitrator.hpp"
#include "testing/inspect.hpp"

namespace libero::testing {

namespace {
const Arbitrator* asArbitrator(const Behavior& b) { return dynamic_cast<const Arbitrator*>(&b); }
}  // namespace

bool isArbitrator(const Behavior& b) { return asArbitrator(b) != nullptr; }

std::vector<std::string> optionNames(const Behavior& arbitrator) {
  std::vector<std::string> out;
  if (const Arbitrator* a = asArbitrator(arbitrator))
    for (const auto& o : a->spec().options) out.push_back(o.name);
  return out;
}

int intentionIndex(const Behavior& arbitrator) {
  const Arbitrator* a = asArbitrator(arbitrator);
  return a ? a->intention() : -1;
}

std::string intentionOf(const Behavior& arbitrator) {
  const Arbitrator* a = asArbitrator(arbitrator);
  if (!a || a->intention() < 0) return "none";
  return a->spec().options[static_cast<std::size_t>(a->intention())].name;
}

std::vector<std::string> optionKeys(const Behavior& arbitrator) {
  std::vector<std::string> out;
  if (const Arbitrator* a = asArbitrator(arbitrator))
    for (const auto& o : a->spec().options)
      out.push_back(o.where.str() + " option " + o.name + " of " +
                    std::string(arbitrator.info().name()));
  return out;
}

}  // namespace libero::testing
