#include "tree/trace_path.hpp"

#include "tree/nodes.hpp"

namespace libero {

namespace {

void collect(const Behavior& node, std::vector<const Behavior*>& out) {
  if (node.status() != Status::Running) return;
  out.push_back(&node);
  for (const auto& c : node.children()) collect(*c, out);
}

bool shown(const Behavior& node, bool isRoot) {
  const NodeInfo& info = node.info();
  return isRoot || info.name() != info.id() || !isBuiltinTreeNode(info.id());
}

// Appends the path of every running leaf-most node below `node` to `out`.
void describe(const Behavior& node, bool isRoot, const std::string& prefix, std::string& out) {
  std::string here = prefix;
  if (shown(node, isRoot)) {
    if (!here.empty()) here += '/';
    here += node.info().name();
  }
  bool any = false;
  for (const auto& c : node.children()) {
    if (c->status() != Status::Running) continue;
    any = true;
    describe(*c, false, here, out);
  }
  if (!any) out += (out.empty() ? "" : " | ") + here;
}

}  // namespace

void activePath(const Behavior& root, std::vector<const Behavior*>& out) {
  out.clear();
  collect(root, out);
}

std::vector<const Behavior*> activePath(const Behavior& root) {
  std::vector<const Behavior*> out;
  collect(root, out);
  return out;
}

std::string describeActive(const Behavior& root) {
  std::string out;
  if (root.status() == Status::Running) describe(root, true, "", out);
  return out;
}

}  // namespace libero
