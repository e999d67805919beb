#include <libero/behavior.hpp>
#include <libero/expression.hpp>
#include <libero/node.hpp>

namespace libero {

const Value PortBinding::kNoValue;
const PortBinding PortBinding::kUnbound;
const std::string_view NodeInfo::kNoText;

void NodeInfo::appendPath(std::string& out) const {
  if (parent) {
    parent->appendPath(out);
    out += '/';
  }
  out += segment();
  if (ordinal) {
    out += '#';
    out += std::to_string(ordinal);
  }
}

std::string NodeInfo::path() const {
  std::string out;
  appendPath(out);
  return out;
}

void throwUnsetInput(const TickContext& ctx, const PortBinding& binding) {
  throw PortError("input port '" + std::string(binding.name()) + "' reads blackboard entry '" +
                  std::string(ctx.blackboard->schema().key(binding.slot())) +
                  "', which was never written");
}

NodeConfig::NodeConfig(const NodeInfo& info, const NodeManifest& manifest,
                       std::span<const PortBinding> ports, const ParamTable& params,
                       std::vector<std::unique_ptr<Behavior>> children)
    : info_(info),
      manifest_(manifest),
      ports_(ports),
      params_(params),
      children_(std::move(children)) {}

const PortBinding* NodeConfig::binding(std::string_view port) const {
  for (const auto& b : ports_)
    if (b.name() == port) return &b;
  return nullptr;
}

const PortBinding& NodeConfig::require(const std::string& port, ValueType type) const {
  const PortBinding* b = binding(port);
  if (!b)
    throw std::logic_error(std::string(info_.id()) + " asks for port '" + port +
                           "' that its manifest does not declare");
  if (b->type() != type && b->type() != ValueType::Any)
    throw std::logic_error(std::string(info_.id()) + " reads port '" + port + "' as " +
                           std::string(toString(type)) + " but declares it as " +
                           std::string(toString(b->type())));
  return *b;
}

ScriptError::ScriptError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.str() + ": " + message), where_(std::move(where)) {}

}  // namespace libero
