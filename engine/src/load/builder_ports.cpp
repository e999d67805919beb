// Port binding, scripts and the finishing steps of the builder.
#include "load/builder_impl.hpp"

#include <algorithm>
#include <cctype>
#include <new>
#include <set>
#include <type_traits>
#include <unordered_set>

namespace libero {

std::string literalForm(ValueType type) {
  return type == ValueType::Vec2    ? "write x;y"
         : type == ValueType::Pose2 ? "write x;y;theta"
                                    : std::string();
}

namespace {
// The shape of a blackboard key as written: letters, digits, '_', '/' and '@'.
bool looksLikeKey(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '@' || c == '/';
  });
}
}  // namespace

bool isPortName(std::string_view name) {
  // An ASCII letter, as BT.CPP port names start: std::isalpha is a call into the C library
  // (and depends on the locale), for every attribute of every node.
  return !name.empty() && static_cast<unsigned char>((name[0] | 0x20) - 'a') < 26;
}

std::optional<std::string_view> referencedKey(std::string_view value, std::string_view portName) {
  if (value.size() >= 2 && value.front() == '{' && value.back() == '}') {
    const std::string_view key = value.substr(1, value.size() - 2);
    return key == "=" ? portName : key;
  }
  if (value == "=") return portName;
  return std::nullopt;
}

std::span<PortBinding> Builder::bindPorts(const NodeManifest& manifest, const NodeDef& def,
                                          const std::vector<std::string>& extraAttributes) {
  auto* bindings = manifest.ports.empty()
                       ? nullptr
                       : static_cast<PortBinding*>(specMemory(
                             manifest.ports.size() * sizeof(PortBinding), alignof(PortBinding)));
  std::size_t bound = 0;
  // One pass over the attributes finds each port's attribute and every unknown one. Most kinds
  // have a few ports: their attributes are noted on the stack.
  constexpr std::size_t kInline = 16;
  const std::size_t nPorts = manifest.ports.size();
  const AttributeDef* inlineFor[kInline] = {};
  std::vector<const AttributeDef*> heapFor;
  const AttributeDef** attributeFor = inlineFor;
  if (nPorts > kInline) {
    heapFor.assign(nPorts, nullptr);
    attributeFor = heapFor.data();
  }
  for (const auto& a : def.attributes) {
    if (isReservedAttribute(a.name) || !isPortName(a.name)) continue;
    std::size_t k = 0;
    while (k < nPorts && manifest.ports[k].name != a.name) ++k;
    if (k < nPorts) {
      if (!attributeFor[k]) attributeFor[k] = &a;
      continue;
    }
    if (std::find(extraAttributes.begin(), extraAttributes.end(), a.name) != extraAttributes.end())
      continue;
    std::vector<std::string> names;
    for (const auto& p : manifest.ports) names.push_back(p.name);
    std::string hint = didYouMean(a.name, names);
    if (hint.empty())
      hint =
          names.empty() ? manifest.id + " has no ports" : "ports of " + manifest.id + ": " + [&] {
            std::string s;
            for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
            return s;
          }();
    diag_.error(a.where, "'" + manifest.id + "' has no port named '" + a.name + "'", hint);
  }
  for (std::size_t k = 0; k < nPorts; ++k) {
    const PortSpec& port = manifest.ports[k];
    PortBinding& b = *new (bindings + bound++) PortBinding();
    b.spec = &port;
    const AttributeDef* attr = attributeFor[k];
    // References, not copies: this runs for every port of every node.
    const std::string* textPtr = nullptr;
    const SourceLocation* wherePtr = &def.where;
    if (attr) {
      textPtr = &attr->value;
      wherePtr = &attr->where;
    } else if (port.defaultValue) {
      textPtr = &*port.defaultValue;
    } else {
      diag_.error(def.where,
                  "'" + manifest.id + "' is missing the required port '" + port.name + "' (" +
                      std::string(toString(port.type)) + ")",
                  port.description.empty() ? std::string() : port.description);
      continue;
    }
    const std::string& text = *textPtr;
    const SourceLocation& where = *wherePtr;
    if (auto k = referencedKey(text, port.name)) {
      if (k->empty()) {
        diag_.error(where, "empty blackboard reference in port '" + port.name + "'");
      } else {
        b.bindSlot(key(*k, port.type, where));
      }
    } else if (port.literalNamesEntry && looksLikeKey(text)) {
      b.bindSlot(key(text, port.type, where));
    } else if (port.direction != PortDirection::Input) {
      // Suggest the key the author probably meant: the literal itself when it looks like a key.
      diag_.error(
          where,
          "output port '" + port.name + "' of '" + manifest.id + "' needs a blackboard reference",
          "write " + port.name + "=\"{" + (looksLikeKey(text) ? text : port.name) + "}\"");
    } else if (!port.choices.empty() &&
               std::find(port.choices.begin(), port.choices.end(), text) == port.choices.end()) {
      reportChoice(manifest, port, text, where);
    } else if (auto v = parseLiteral(port.type, text)) {
      b.bindLiteral(new (specMemory(sizeof(Value), alignof(Value))) Value(std::move(*v)));
    } else {
      diag_.error(where,
                  "'" + text + "' is not a valid " + std::string(toString(port.type)) +
                      " for port '" + port.name + "' of '" + manifest.id + "'",
                  literalForm(port.type));
    }
  }
  return {bindings, bound};
}

void Builder::reportChoice(const NodeManifest& manifest, const PortSpec& port,
                           const std::string& text, const SourceLocation& where) {
  std::string list;
  for (std::size_t i = 0; i < port.choices.size(); ++i)
    list += (i == 0 ? "" : i + 1 == port.choices.size() ? " or " : ", ") + port.choices[i];
  diag_.error(where,
              "'" + text + "' is not a value of port '" + port.name + "' of '" + manifest.id +
                  "': expected " + list,
              didYouMean(text, port.choices));
}

void Builder::expression(const std::string& text, const SourceLocation& where, ExpressionUse use,
                         const Expression** target) {
  auto names = scripts().parse(text, use, Dialect::Auto, where, diag_);
  if (!names) return;
  // Assignments create their keys now (BT.CPP `:=`), so that later reads resolve.
  for (const auto& w : names->writes) {
    if (params_.find(w) != kNoParam) {
      diag_.error(where, "'" + w + "' is a parameter; scripts cannot assign parameters");
      return;
    }
    key(w, ValueType::Any, where);
  }
  pending_.push_back({text, where, use, target, std::move(*names), scopes_});
}

void Builder::hooks(const NodeDef& def, NodeSpec& spec) {
  // Hook attributes start with '_': most elements have none, and get no NodeHooks at all.
  if (std::none_of(def.attributes.begin(), def.attributes.end(),
                   [](const AttributeDef& a) { return !a.name.empty() && a.name[0] == '_'; }))
    return;
  NodeHooks*& hooks = data_->hooks[&spec];
  if (!hooks) hooks = new (specMemory(sizeof(NodeHooks), alignof(NodeHooks))) NodeHooks();
  static_assert(std::is_trivially_destructible_v<NodeHooks>, "the arena runs no destructor for it");
  NodeHooks& h = *hooks;
  struct Hook {
    const char* name;
    const Expression** target;
    ExpressionUse use;
  };
  const Hook all[] = {{"_failureIf", &h.failureIf, ExpressionUse::Condition},
                      {"_successIf", &h.successIf, ExpressionUse::Condition},
                      {"_skipIf", &h.skipIf, ExpressionUse::Condition},
                      {"_while", &h.whileTrue, ExpressionUse::Condition},
                      {"_onSuccess", &h.onSuccess, ExpressionUse::Script},
                      {"_onFailure", &h.onFailure, ExpressionUse::Script},
                      {"_onHalted", &h.onHalted, ExpressionUse::Script},
                      {"_post", &h.post, ExpressionUse::Script}};
  for (const Hook& hook : all) {
    if (const AttributeDef* a = def.attribute(hook.name)) {
      if (a->value.empty()) {
        diag_.error(a->where, std::string(hook.name) + " is empty; write a condition or remove it");
        continue;
      }
      expression(a->value, a->where, hook.use, hook.target);
    }
  }
}

void Builder::compilePending() {
  for (auto& p : pending_) {
    auto saved = std::move(scopes_);
    scopes_ = p.scopes;
    std::vector<ResolvedName> resolved;
    bool ok = true;
    auto resolveName = [&](const std::string& name, bool write) {
      ResolvedName r;
      r.name = name;
      if (!write) {
        ParamId pid = params_.find(name);
        if (pid != kNoParam) {
          r.kind = ResolvedName::Kind::Param;
          r.param = pid;
          r.type = params_.spec(pid).type;
          resolved.push_back(r);
          return;
        }
      }
      SlotId slot = resolve(scopes_.size() - 1, name, ValueType::Any, p.where, write);
      if (slot == kNoSlot) {
        auto candidates = schema_.keys();
        for (const auto& n : params_.names()) candidates.push_back(n);
        // A scope's own keys (an option's state_time, its arguments) are in the schema under
        // the scope's prefix: offered as the script spells them.
        for (const ScopeFrame& f : scopes_)
          candidates.insert(candidates.end(), f.locals.begin(), f.locals.end());
        diag_.error(p.where, "unknown name '" + name + "' in '" + p.text + "'",
                    didYouMean(name, candidates));
        ok = false;
        return;
      }
      markReferenced(slot);
      r.slot = slot;
      r.type = schema_.info(slot).type;
      resolved.push_back(r);
    };
    for (const auto& n : p.names.reads) resolveName(n, false);
    for (const auto& n : p.names.writes)
      if (std::none_of(resolved.begin(), resolved.end(),
                       [&](const ResolvedName& r) { return r.name == n; }))
        resolveName(n, true);
    scopes_ = std::move(saved);
    if (!ok) continue;
    *p.target = scripts().compile(p.text, p.use, Dialect::Auto, p.where, resolved, diag_);
  }
  pending_.clear();
}

void Builder::finish() {
  compilePending();
  reportUnusedRemaps();  // after the scripts, whose names are uses too
  for (auto& f : whenBuilt_) f();
  whenBuilt_.clear();
}

std::shared_ptr<const Program> Builder::build(const std::vector<Document>& docs,
                                              const std::string& mainName,
                                              const SourceLocation& mainWhere) {
  addDocuments(docs);
  std::string main;
  if (!chooseMain(docs, mainName, false, main, mainWhere)) return nullptr;
  data_->mainId = main;
  data_->root = compileReference(main, *definition(main), main);
  finish();
  if (!diag_.empty() || !data_->root) return nullptr;
  placePaths();
  // Node table in pre-order of the main behaviour, kept at its size: grown by doubling, its
  // spare room was 8 bytes per node of a 10,000-node program.
  data_->nodes.reserve(data_->specs.size());  // every node has a spec
  std::uint32_t index = 0;
  std::vector<const NodeSpec*> stack{data_->root};
  while (!stack.empty()) {
    const NodeSpec* s = stack.back();
    stack.pop_back();
    const_cast<NodeSpec*>(s)->info.index = index++;
    data_->nodes.push_back(&s->info);
    for (auto it = s->children().rbegin(); it != s->children().rend(); ++it) stack.push_back(*it);
  }
  std::erase_if(data_->specs, [](const NodeSpec* s) { return !s->ownsMemory(); });
  data_->specs.shrink_to_fit();
  return std::make_shared<const Program>(std::move(data_));
}

std::shared_ptr<const Program> buildProgram(const Registry& registry, BlackboardSchema& schema,
                                            ParamTable& params,
                                            const std::vector<Document>& documents,
                                            const std::string& main, Diagnostics& diag) {
  return buildProgram(registry, schema, params, documents, main, {}, diag);
}

std::shared_ptr<const Program> buildProgram(const Registry& registry, BlackboardSchema& schema,
                                            ParamTable& params,
                                            const std::vector<Document>& documents,
                                            const std::string& main,
                                            const SourceLocation& mainWhere, Diagnostics& diag) {
  Diagnostics local;
  Builder builder(registry, schema, params, local);
  auto program = builder.build(documents, main, mainWhere);
  // Each problem once: a definition called from several places is compiled at each, and
  // reports its own mistakes (same place, same words) at each.
  diag.appendOnce(local);
  return program;
}

}  // namespace libero
