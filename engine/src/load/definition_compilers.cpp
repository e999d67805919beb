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

namespace {
std::map<std::string, NodeCompiler>& nodeCompilers() {
  static std::map<std::string, NodeCompiler> all;
  return all;
}
}  // namespace

void registerNodeCompiler(const std::string& id, NodeCompiler compiler) {
  nodeCompilers()[id] = std::move(compiler);
}

const NodeCompiler* findNodeCompiler(const std::string& id) {
  auto it = nodeCompilers().find(id);
  return it == nodeCompilers().end() ? nullptr : &it->second;
}

std::vector<std::string> nodeCompilerIds() {
  std::vector<std::string> ids;
  for (const auto& [id, c] : nodeCompilers()) ids.push_back(id);
  return ids;
}

std::vector<std::string> definitionTags() {
  std::vector<std::string> tags;
  for (const auto& [t, c] : compilers()) tags.push_back(t);
  return tags;
}

}  // namespace libero
