#include <libero/definition.hpp>

namespace libero {

const AttributeDef* NodeDef::attribute(std::string_view name) const {
  for (const auto& a : attributes)
    if (a.name == name) return &a;
  return nullptr;
}

std::string NodeDef::attributeOr(std::string_view name, std::string fallback) const {
  const AttributeDef* a = attribute(name);
  return a ? a->value : std::move(fallback);
}

}  // namespace libero
