#pragma once
// Compiles <Arbitrator> elements (top-level definitions and arbitrators written inline as an
// option's body) into ArbitratorSpecs, reporting every problem with its location.
#include "bdi/arbitrator_spec.hpp"
#include "load/build_context.hpp"

#include <map>
#include <optional>
#include <string>

namespace libero {

class ArbitratorCompiler {
 public:
  explicit ArbitratorCompiler(BuildContext& ctx) : ctx_(ctx) {}

  // `callSite` carries the node's name (the definition itself for the main behaviour, the
  // <SubTree> that references it, or the inline element); `id` names the node kind in traces.
  const NodeSpec* compile(const NodeDef& def, const NodeDef& callSite, const std::string& id,
                          const std::string& path, bool isInline);

 private:
  void compileOption(const NodeDef& def, ArbitratorSpec& spec, const std::string& arbitratorPath,
                     std::map<std::string, SourceLocation>& names);
  const NodeSpec* compileBody(const NodeDef& body, const std::string& optionName,
                              const std::string& path);
  void conditionText(const AttributeDef& a, const std::string& option, ConditionSpec& out);
  void conditionElement(const NodeDef& e, ArbitratorSpec& spec, const std::string& path,
                        ConditionSpec& out);
  void utilityText(const AttributeDef& a, const std::string& option, UtilitySpec& out);
  int addChild(ArbitratorSpec& spec, const NodeSpec* child);
  void checkAttributes(const NodeDef& def, const std::vector<std::string>& allowed,
                       const std::string& what);
  void error(const SourceLocation& where, std::string message, std::string hint = {});

  BuildContext& ctx_;
  bool ok_ = true;
};

// "1.5" -> 1.5; nullopt unless the whole text (spaces aside) is one finite number.
std::optional<double> parseNumber(const std::string& text);

}  // namespace libero
