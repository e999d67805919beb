#include <libero/registry.hpp>

namespace libero {

bool Registry::add(NodeManifest manifest, NodeFactory factory, std::string* error) {
  return add(NodeKind{std::move(manifest), std::move(factory), {}}, error);
}

bool Registry::add(NodeKind kind, std::string* error) {
  const NodeManifest& manifest = kind.manifest;
  auto it = kinds_.find(manifest.id);
  if (it != kinds_.end()) {
    if (error)
      *error = "node '" + manifest.id + "' from " + manifest.plugin + " is already registered by " +
               it->second.manifest.plugin;
    return false;
  }
  std::string id = manifest.id;
  kinds_.emplace(std::move(id), std::move(kind));
  return true;
}

const NodeKind* Registry::find(const std::string& id) const {
  auto it = kinds_.find(id);
  return it == kinds_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::ids() const {
  std::vector<std::string> out;
  for (const auto& [id, k] : kinds_) out.push_back(id);
  return out;
}

}  // namespace libero
