#include <libero/program.hpp>

#include "load/spec.hpp"
#include "script/script_compiler.hpp"

namespace libero {

ProgramData::~ProgramData() {
  // Parents before children would be as good: a spec does not own the specs it points to.
  for (auto it = specs.rbegin(); it != specs.rend(); ++it) (*it)->~NodeSpec();
}

std::unique_ptr<Behavior> Instantiator::make(const NodeSpec& spec) const {
  auto b = spec.create(*this);
  if (spec.hooks && spec.hooks->any()) b->setHooks(spec.hooks);
  return b;
}

std::vector<std::unique_ptr<Behavior>> Instantiator::makeChildren(const NodeSpec& spec) const {
  std::vector<std::unique_ptr<Behavior>> out;
  out.reserve(spec.children.size());
  for (const NodeSpec* c : spec.children) out.push_back(make(*c));
  return out;
}

std::unique_ptr<Behavior> KindSpec::create(const Instantiator& in) const {
  NodeConfig config(info, kind->manifest, ports, in.params(), in.makeChildren(*this));
  return kind->factory(config);
}

Program::Program(std::unique_ptr<ProgramData> data) : data_(std::move(data)) {}
Program::~Program() = default;

std::unique_ptr<Behavior> Program::instantiate() const {
  return Instantiator(*data_->params).make(*data_->root);
}

std::unique_ptr<Behavior> Program::instantiate(const std::string& id) const {
  auto it = data_->definitions.find(id);
  if (it == data_->definitions.end()) return nullptr;
  return Instantiator(*data_->params).make(*it->second);
}

std::unique_ptr<Behavior> Program::instantiate(const NodeInfo& node) const {
  // Down from the root by pre-order index: the child to follow is the last one at or before it.
  const NodeSpec* at = data_->root;
  while (at && &at->info != &node) {
    const NodeSpec* next = nullptr;
    for (const NodeSpec* c : at->children) {
      if (c->info.index > node.index) break;
      next = c;
    }
    at = next;
  }
  return at ? Instantiator(*data_->params).make(*at) : nullptr;
}

bool Program::defines(const std::string& id) const { return data_->definitions.count(id) > 0; }
const std::string& Program::mainId() const { return data_->mainId; }
const std::vector<const NodeInfo*>& Program::nodes() const { return data_->nodes; }
const std::vector<std::string>& Program::files() const { return data_->files; }

}  // namespace libero
