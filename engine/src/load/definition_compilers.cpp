#include "load/build_context.hpp"

namespace libero {

namespace {
std::map<std::string, DefinitionCompiler>& compilers() {
  static std::map<std::string, DefinitionCompiler> all;
  return all;
}
}  // namespace

void registerDefinitionCompiler(const std::string& tag, DefinitionCompiler compiler) {
  compilers()[tag] = std::move(compiler);
}

const DefinitionCompiler* findDefinitionCompiler(const std::string& tag) {
  auto it = compilers().find(tag);
  return it == compilers().end() ? nullptr : &it->second;
}

std::vector<std::string> definitionTags() {
  std::vector<std::string> tags;
  for (const auto& [t, c] : compilers()) tags.push_back(t);
  return tags;
}

}  // namespace libero
