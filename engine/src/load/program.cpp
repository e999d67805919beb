#include <libero/program.hpp>

#include <algorithm>
#include <bit>

#include "load/spec.hpp"
#include "script/script_compiler.hpp"

namespace libero {

ProgramData::~ProgramData() {
  // Parents before children would be as good: a spec does not own the specs it points to.
  for (auto it = specs.rbegin(); it != specs.rend(); ++it) (*it)->~NodeSpec();
}

void NodeSpec::setChildren(std::span<const NodeSpec* const> all, Arena& arena) {
  if (all.empty()) return;
  childAt_ = static_cast<const NodeSpec**>(
      arena.allocate(all.size() * sizeof(NodeSpec*), alignof(NodeSpec*)));
  std::copy(all.begin(), all.end(), childAt_);
  childCount_ = static_cast<std::uint32_t>(all.size());
  exact_ = 1;
}

void NodeSpec::addChild(const NodeSpec* child, Arena& arena) {
  const std::uint32_t count = childCount_;
  if (exact_ || count == 0 || std::has_single_bit(count)) {  // full
    const std::size_t room = std::bit_ceil(count + 1);
    auto* grown =
        static_cast<const NodeSpec**>(arena.allocate(room * sizeof(NodeSpec*), alignof(NodeSpec*)));
    std::copy(childAt_, childAt_ + count, grown);
    childAt_ = grown;  // the old array stays in the arena, unused: few specs add children
    exact_ = 0;
  }
  childAt_[childCount_++] = child;
}

Instantiator::Instantiator(const ProgramData& program)
    : params_(*program.params), hooks_(program.hooks) {}

std::unique_ptr<Behavior> Instantiator::make(const NodeSpec& spec) const {
  auto b = spec.create(*this);
  if (!hooks_.empty())
    if (auto h = hooks_.find(&spec); h != hooks_.end() && h->second->any()) b->setHooks(h->second);
  return b;
}

std::vector<std::unique_ptr<Behavior>> Instantiator::makeChildren(const NodeSpec& spec) const {
  std::vector<std::unique_ptr<Behavior>> out;
  out.reserve(spec.children().size());
  for (const NodeSpec* c : spec.children()) out.push_back(make(*c));
  return out;
}

std::unique_ptr<Behavior> KindSpec::create(const Instantiator& in) const {
  NodeConfig config(info, kind->manifest, ports(), in.params(), in.makeChildren(*this));
  return kind->factory(config);
}

Program::Program(std::unique_ptr<ProgramData> data) : data_(std::move(data)) {}
Program::~Program() = default;

std::unique_ptr<Behavior> Program::instantiate() const {
  return Instantiator(*data_).make(*data_->root);
}

std::unique_ptr<Behavior> Program::instantiate(const std::string& id) const {
  auto it = data_->definitions.find(id);
  if (it == data_->definitions.end()) return nullptr;
  return Instantiator(*data_).make(*it->second);
}

namespace {
// The spec of `node` in the main behaviour, or null: down from the root by pre-order index, the
// child to follow is the last one at or before it.
const NodeSpec* specAt(const NodeSpec* at, const NodeInfo& node) {
  while (at && &at->info != &node) {
    const NodeSpec* next = nullptr;
    for (const NodeSpec* c : at->children()) {
      if (c->info.index > node.index) break;
      next = c;
    }
    at = next;
  }
  return at;
}
}  // namespace

std::unique_ptr<Behavior> Program::instantiate(const NodeInfo& node) const {
  const NodeSpec* at = specAt(data_->root, node);
  return at ? Instantiator(*data_).make(*at) : nullptr;
}

void Program::tickMemory(const NodeInfo& node,
                         const std::function<void(const void*, std::size_t)>& range) const {
  std::vector<const NodeSpec*> stack;
  if (const NodeSpec* at = specAt(data_->root, node)) stack.push_back(at);
  while (!stack.empty()) {
    const NodeSpec* s = stack.back();
    stack.pop_back();
    s->tickMemory(range);
    // In pre-order, as the builder laid the specs out in the arena.
    for (auto c = s->children().rbegin(); c != s->children().rend(); ++c) stack.push_back(*c);
  }
}

void KindSpec::tickMemory(const MemoryRange& range) const {
  range(ports().data(), ports().size_bytes());
  for (const PortBinding& p : ports())
    if (const Value* v = p.literalValue()) range(v, sizeof(Value));
}

bool Program::defines(const std::string& id) const { return data_->definitions.count(id) > 0; }
const std::string& Program::mainId() const { return data_->mainId; }
const std::vector<const NodeInfo*>& Program::nodes() const { return data_->nodes; }
const std::vector<std::string>& Program::files() const { return data_->files; }

}  // namespace libero
