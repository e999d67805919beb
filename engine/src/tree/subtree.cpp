// <BehaviorTree ID="..."> definitions and the SubTree node that runs one where it is referenced.
#include "load/build_context.hpp"

namespace libero {

namespace {

// Runs the referenced tree's root; a finished root is reset, as every decorator does.
class SubTreeNode final : public Behavior {
 public:
  SubTreeNode(const NodeInfo& info, std::unique_ptr<Behavior> root) : Behavior(info) {
    std::vector<std::unique_ptr<Behavior>> children;
    children.push_back(std::move(root));
    setChildren(std::move(children));
  }

 private:
  Status onTick(TickContext& ctx) override {
    if (status() == Status::Idle) setStatus(Status::Running);
    Status s = child(0).tick(ctx);
    if (isCompleted(s)) child(0).reset();
    return s;
  }
};

struct SubTreeSpec : NodeSpec {
  std::unique_ptr<Behavior> create(const Instantiator& in) const override {
    return std::make_unique<SubTreeNode>(info, in.make(*children().front()));
  }
};

const NodeSpec* compileBehaviorTree(const NodeDef& def, const NodeDef& callSite,
                                    std::string_view path, BuildContext& ctx) {
  if (def.children.size() != 1) {
    ctx.diag().error(def.where, "<BehaviorTree ID=\"" + def.attributeOr("ID") +
                                    "\"> must have exactly one root node, found " +
                                    std::to_string(def.children.size()));
    return nullptr;
  }
  const std::string id = def.attributeOr("ID");
  auto* spec = ctx.makeSpec<SubTreeSpec>(callSite, id, path);
  const NodeSpec* root =
      ctx.compileNode(def.children.front(), ctx.childPath(path, def.children, 0));
  if (!root) return nullptr;
  ctx.addChild(*spec, root);
  return spec;
}

[[maybe_unused]] const bool registered =
    (registerDefinitionCompiler("BehaviorTree", compileBehaviorTree), true);

}  // namespace

}  // namespace libero
