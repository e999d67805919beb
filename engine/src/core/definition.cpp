#include <libero/definition.hpp>

namespace libero {

std::string NodeDef::attributeOr(std::string_view name, std::string fallback) const {
  const AttributeDef* a = attribute(name);
  return a ? a->value : std::move(fallback);
}

}  // namespace libero
