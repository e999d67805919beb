// The builder: Definition + Registry -> Program. It resolves every name, binds ports to
// blackboard slots, compiles scripts, and reports every problem it finds with its location.
#include "load/builder_impl.hpp"

#include <algorithm>
#include <set>

namespace libero {

namespace {

bool isPortName(std::string_view name) {
  return !name.empty() && std::isalpha(static_cast<unsigned char>(name[0]));
}

std::uint64_t fnv(std::uint64_t h, std::string_view s) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return (h ^ 0xff) * 1099511628211ull;
}

// {key}, {=} or a literal.
std::optional<std::string> referencedKey(const std::string& value, const std::string& portName) {
  if (value.size() >= 2 && value.front() == '{' && value.back() == '}') {
    std::string key = value.substr(1, value.size() - 2);
    if (key == "=") return portName;
    return key;
  }
  if (value == "=") return portName;
  return std::nullopt;
}

}  // namespace

bool isHookAttribute(std::string_view name) {
  static const std::set<std::string_view> names = {"_failureIf", "_successIf", "_skipIf", "_while",
                                                   "_onSuccess", "_onFailure", "_onHalted", "_post"};
  return names.count(name) > 0;
}

bool isReservedAttribute(std::string_view name) {
  return name == "name" || name == "ID" || name == "_autoremap" || isHookAttribute(name);
}

// ---------------------------------------------------------------------------------------------

Builder::Builder(const Registry& registry, BlackboardSchema& schema, ParamTable& params, Diagnostics& diag)
    : registry_(registry), schema_(schema), params_(params), diag_(diag), data_(std::make_unique<ProgramData>()) {
  data_->scripts = makeLuaScriptCompiler();
  data_->params = &params_;
  scopes_.push_back({"", {}, false, {}});
}

void Builder::fillInfo(NodeSpec& spec, const NodeDef& def, const std::string& id, const std::string& path) {
  spec.info.id = id;
  spec.info.name = def.attributeOr("name", id);
  spec.info.path = path;
  spec.info.where = def.where;
  std::uint64_t h = fnv(1469598103934665603ull, def.tag);
  std::vector<std::pair<std::string, std::string>> attrs;
  for (const auto& a : def.attributes) attrs.emplace_back(a.name, a.value);
  std::sort(attrs.begin(), attrs.end());
  for (const auto& [n, v] : attrs) h = fnv(fnv(h, n), v);
  for (const auto& c : def.children) h = fnv(fnv(h, c.tag), c.attributeOr("name"));
  spec.info.fingerprint = h;
}

void Builder::adopt(std::unique_ptr<NodeSpec> spec) { data_->specs.push_back(std::move(spec)); }

const NodeDef* Builder::definition(const std::string& id) const {
  auto it = definitions_.find(id);
  return it == definitions_.end() ? nullptr : it->second;
}

std::string Builder::childPath(const std::string& parentPath, const std::vector<NodeDef>& siblings,
                               std::size_t i) const {
  auto nameOf = [](const NodeDef& d) {
    std::string id = d.tag == "SubTree" || d.tag == "Action" || d.tag == "Condition" || d.tag == "Control" ||
                             d.tag == "Decorator"
                         ? d.attributeOr("ID", d.tag)
                         : d.tag;
    return d.attributeOr("name", id);
  };
  std::string name = nameOf(siblings[i]);
  int same = 0, before = 0;
  for (std::size_t j = 0; j < siblings.size(); ++j) {
    if (nameOf(siblings[j]) == name) {
      ++same;
      if (j < i) ++before;
    }
  }
  std::string path = parentPath.empty() ? name : parentPath + "/" + name;
  if (same > 1) path += "#" + std::to_string(before + 1);
  return path;
}

// ---- documents ------------------------------------------------------------------------------

void Builder::addDocuments(const std::vector<Document>& docs) {
  for (const auto& doc : docs) {
    data_->files.push_back(doc.path);
    for (const auto& def : doc.definitions) {
      if (def.tag == "TreeNodesModel") {
        for (const auto& m : def.children)
          if (m.tag == "SubTree") models_[m.attributeOr("ID")] = &m;
        continue;
      }
      const AttributeDef* id = def.attribute("ID");
      if (!id || id->value.empty()) {
        diag_.error(def.where, "<" + def.tag + "> needs an ID attribute");
        continue;
      }
      if (!findDefinitionCompiler(def.tag)) {
        auto tags = definitionTags();
        diag_.error(def.where, "unknown definition <" + def.tag + ">", didYouMean(def.tag, tags));
        continue;
      }
      if (registry_.find(id->value)) {
        diag_.error(id->where, "definition ID '" + id->value + "' is already the name of a registered node");
        continue;
      }
      auto [it, inserted] = definitions_.emplace(id->value, &def);
      if (!inserted) {
        diag_.error(id->where, "duplicate definition ID '" + id->value + "'",
                    "first defined at " + it->second->where.str());
      }
    }
  }
}

std::vector<std::string> Builder::definitionIds() const {
  std::vector<std::string> ids;
  for (const auto& [id, d] : definitions_) ids.push_back(id);
  return ids;
}

// ---- nodes ----------------------------------------------------------------------------------

const NodeSpec* Builder::compileNode(const NodeDef& def, const std::string& path) {
  if (def.tag == "SubTree") {
    const AttributeDef* id = def.attribute("ID");
    if (!id) {
      diag_.error(def.where, "<SubTree> needs an ID attribute naming the tree to run");
      return nullptr;
    }
    if (!def.children.empty()) diag_.error(def.children.front().where, "<SubTree> takes no children");
    const NodeSpec* spec = compileReference(id->value, def, path);
    // Its own pre/post-conditions run in the caller's scope (BT.CPP §5).
    if (spec) hooks(def, const_cast<NodeSpec*>(spec)->hooks);
    return spec;
  }
  std::string id = def.tag;
  const bool explicitForm = def.tag == "Action" || def.tag == "Condition" || def.tag == "Control" || def.tag == "Decorator";
  if (explicitForm) {
    const AttributeDef* a = def.attribute("ID");
    if (!a) {
      diag_.error(def.where, "<" + def.tag + "> needs an ID attribute naming the node");
      return nullptr;
    }
    id = a->value;
  } else if (const AttributeDef* a = def.attribute("ID")) {
    diag_.error(a->where, "<" + def.tag + "> is already a node ID; an ID attribute is only allowed on "
                          "<Action>, <Condition>, <Control>, <Decorator> and <SubTree>");
  }
  const NodeKind* kind = registry_.find(id);
  if (!kind) {
    if (definition(id)) {
      diag_.error(def.where, "'" + id + "' is a definition, not a node",
                  "reference it as <SubTree ID=\"" + id + "\"/>");
    } else {
      auto candidates = registry_.ids();
      for (const auto& d : definitionIds()) candidates.push_back(d);
      diag_.error(def.where, "unknown node '" + id + "'", didYouMean(id, candidates));
    }
    return nullptr;
  }
  const NodeManifest& m = kind->manifest;
  const int n = static_cast<int>(def.children.size());
  if (n < m.minChildren || (m.maxChildren >= 0 && n > m.maxChildren)) {
    std::string expected = m.maxChildren == 0   ? "no children"
                           : m.maxChildren == 1 ? "exactly 1 child"
                           : m.maxChildren < 0  ? "at least " + std::to_string(m.minChildren) + " child" +
                                                     (m.minChildren == 1 ? "" : "ren")
                                                : std::to_string(m.minChildren) + " to " + std::to_string(m.maxChildren) + " children";
    diag_.error(def.where, std::string(toString(m.category)) + " '" + id + "' takes " + expected + ", found " +
                               std::to_string(n));
  }
  auto* spec = makeSpec<KindSpec>(def, id, path);
  spec->kind = kind;
  spec->ports = bindPorts(m, def, {});
  for (const auto& p : m.params) {
    if (params_.declare(p) == kNoParam)
      diag_.error(def.where, "parameter '" + p.name + "' of " + id + " clashes in type with another declaration");
  }
  hooks(def, spec->hooks);
  for (std::size_t i = 0; i < def.children.size(); ++i) {
    if (const NodeSpec* c = compileNode(def.children[i], childPath(path, def.children, i))) spec->children.push_back(c);
  }
  return spec;
}

const NodeSpec* Builder::compileReference(const std::string& id, const NodeDef& callSite, const std::string& path) {
  const NodeDef* def = definition(id);
  if (!def) {
    diag_.error(callSite.where, "unknown tree '" + id + "'", didYouMean(id, definitionIds()));
    return nullptr;
  }
  if (std::find(stack_.begin(), stack_.end(), id) != stack_.end()) {
    std::string cycle;
    for (auto it = std::find(stack_.begin(), stack_.end(), id); it != stack_.end(); ++it) cycle += *it + " -> ";
    diag_.error(callSite.where, "cyclic reference: " + cycle + id);
    return nullptr;
  }
  // The call site's attributes remap the definition's keys (BT.CPP SubTree ports).
  std::map<std::string, Remap> remaps;
  bool autoremap = false;
  for (const auto& a : callSite.attributes) {
    if (&callSite == def) break;
    if (a.name == "_autoremap") {
      autoremap = a.value == "true" || a.value == "1";
      continue;
    }
    if (isReservedAttribute(a.name) || !isPortName(a.name)) continue;
    Remap r;
    r.where = a.where;
    if (auto key = referencedKey(a.value, a.name)) r.parentKey = *key;
    else r.literal = a.value, r.isLiteral = true;
    remaps[a.name] = r;
  }
  if (&callSite != def) applyModel(id, callSite, remaps, autoremap);
  const DefinitionCompiler* compiler = findDefinitionCompiler(def->tag);
  stack_.push_back(id);
  // The main behaviour uses the role's blackboard scope itself; a reference gets its own.
  const bool isMain = &callSite == def;
  if (!isMain) pushScope(path, std::move(remaps), autoremap);
  const NodeSpec* spec = (*compiler)(*def, callSite, path, *this);
  if (!isMain) popScope();
  stack_.pop_back();
  if (spec) data_->definitions.emplace(id, spec);
  return spec;
}

// TreeNodesModel SubTree entries: defaults for absent ports, and mandatory ports.
void Builder::applyModel(const std::string& id, const NodeDef& callSite, std::map<std::string, Remap>& remaps,
                         bool autoremap) {
  auto it = models_.find(id);
  if (it == models_.end() || autoremap) return;
  for (const auto& port : it->second->children) {
    std::string name = port.attributeOr("name");
    if (name.empty() || remaps.count(name)) continue;
    const AttributeDef* def = port.attribute("default");
    if (!def) {
      diag_.error(callSite.where, "<SubTree ID=\"" + id + "\"> is missing the mandatory port '" + name + "'",
                  "declared in the TreeNodesModel at " + port.where.str());
      continue;
    }
    Remap r;
    r.where = def->where;
    if (auto key = referencedKey(def->value, name)) r.parentKey = *key;
    else r.literal = def->value, r.isLiteral = true;
    remaps[name] = r;
  }
}

// ---- blackboard scopes ------------------------------------------------------------------------

void Builder::pushScope(const std::string& prefix, std::map<std::string, Remap> remaps, bool autoremap) {
  scopes_.push_back({prefix, std::move(remaps), autoremap, {}});
}

void Builder::popScope() { scopes_.pop_back(); }

SlotId Builder::declareChecked(const std::string& qualified, ValueType type, Scope scope, const SourceLocation& where) {
  SlotId id = schema_.declare(qualified, type, scope);
  if (id == kNoSlot) {
    SlotId existing = schema_.find(qualified);
    auto first = firstUse_.find(existing);
    diag_.error(where, "blackboard entry '" + qualified + "' is used here as " + std::string(toString(type)) +
                           " but it is a " + std::string(toString(schema_.info(existing).type)) + " entry",
                first != firstUse_.end() ? "first declared at " + first->second.str() : std::string());
    return kNoSlot;
  }
  firstUse_.emplace(id, where);
  return id;
}

SlotId Builder::resolve(std::size_t level, std::string key, ValueType type, const SourceLocation& where, bool create) {
  if (!key.empty() && key[0] == '@') {
    level = 0;
    key = key.substr(1);
  }
  while (true) {
    const ScopeFrame& f = scopes_[level];
    if (level > 0 && f.locals.count(key)) {
      const std::string local = f.prefix + "/" + key;
      return create ? declareChecked(local, type, Scope::Subtree, where) : schema_.find(local);
    }
    if (level == 0) {
      SlotId existing = schema_.find(key);
      if (existing != kNoSlot) return create ? declareChecked(key, type, schema_.info(existing).scope, where) : existing;
      return create ? declareChecked(key, type, Scope::Role, where) : kNoSlot;
    }
    std::string local = f.prefix + "/" + key;
    auto r = f.remaps.find(key);
    // World, team and robot entries are visible from every scope (a deliberate difference
    // from BT.CPP, where nothing crosses a subtree boundary unremapped; docs/trees.md).
    if (r == f.remaps.end()) {
      SlotId global = schema_.find(key);
      if (global != kNoSlot && schema_.info(global).scope <= Scope::Robot)
        return create ? declareChecked(key, type, schema_.info(global).scope, where) : global;
    }
    if (r != f.remaps.end()) {
      if (!r->second.isLiteral) {
        key = r->second.parentKey;
        if (!key.empty() && key[0] == '@') {
          level = 0;
          key = key.substr(1);
        } else {
          --level;
        }
        continue;
      }
      return literalSlot(local, r->second, type, where);
    }
    if (f.autoremap && key[0] != '_') {
      --level;
      continue;
    }
    if (!create) return schema_.find(local);
    return declareChecked(local, type, Scope::Subtree, where);
  }
}

// A literal remap (`speed="0.5"` on a SubTree) is a local entry holding that value, typed by its
// first typed use; without one, the literal's own form decides (int, double, else string).
SlotId Builder::literalSlot(const std::string& local, const Remap& remap, ValueType type, const SourceLocation& where) {
  SlotId existing = schema_.find(local);
  if (existing != kNoSlot) return declareChecked(local, type, Scope::Subtree, where);
  ValueType t = type;
  if (t == ValueType::Any) {
    t = parseLiteral(ValueType::Int, remap.literal)      ? ValueType::Int
        : parseLiteral(ValueType::Double, remap.literal) ? ValueType::Double
                                                         : ValueType::String;
  }
  auto v = parseLiteral(t, remap.literal);
  if (!v) {
    diag_.error(remap.where, "'" + remap.literal + "' is not a valid " + std::string(toString(t)),
                "it is used as " + std::string(toString(t)) + " at " + where.str());
    return kNoSlot;
  }
  SlotId id = declareChecked(local, t, Scope::Subtree, where);
  if (id != kNoSlot) schema_.info(id).initial = *v;
  return id;
}

SlotId Builder::key(const std::string& k, ValueType type, const SourceLocation& where) {
  return resolve(scopes_.size() - 1, k, type, where, true);
}

SlotId Builder::localKey(const std::string& k, ValueType type, const SourceLocation& where) {
  ScopeFrame& f = scopes_.back();
  if (scopes_.size() > 1) f.locals.insert(k);
  return declareChecked(f.prefix.empty() ? k : f.prefix + "/" + k, type,
                        scopes_.size() == 1 ? Scope::Role : Scope::Subtree, where);
}

}  // namespace libero
