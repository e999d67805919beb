// The builder's references to definitions (<SubTree> calls and the main behaviour): cycle
// detection, the call's remaps and TreeNodesModel defaults, its own blackboard scope, and the
// check that every remap a call gives is used by the definition it calls.
#include "load/builder_impl.hpp"

#include <algorithm>
#include <set>

namespace libero {

const NodeSpec* Builder::compileReference(const std::string& id, const NodeDef& callSite,
                                          std::string_view path) {
  const NodeDef* def = definition(id);
  if (!def) {
    diag_.error(callSite.where, "unknown tree '" + id + "'", didYouMean(id, definitionIds()));
    return nullptr;
  }
  // Every call expands the tree it calls: trees that each call the next twice double the
  // program at every level (a fuzzer's 3 KB file asked for 2^30 nodes). A program past this
  // size is refused before it takes the memory.
  if (data_->specs.size() - specsBefore_ >= kMaxProgramNodes) {
    if (!tooLarge_)
      diag_.error(callSite.where,
                  "the program expands to more than " + std::to_string(kMaxProgramNodes) +
                      " nodes: every <SubTree> call compiles the tree it calls anew",
                  "look for trees that call another tree several times, over several levels");
    tooLarge_ = true;
    return nullptr;
  }
  if (std::find(stack_.begin(), stack_.end(), id) != stack_.end()) {
    std::string cycle;
    for (auto it = std::find(stack_.begin(), stack_.end(), id); it != stack_.end(); ++it)
      cycle += *it + " -> ";
    diag_.error(callSite.where, "cyclic reference: " + cycle + id);
    return nullptr;
  }
  // The main behaviour uses the role's blackboard scope itself; a reference gets its own, where
  // the call site's attributes remap the definition's keys (BT.CPP SubTree ports).
  const bool isMain = &callSite == def;
  std::map<std::string, Remap> remaps;
  const bool autoremap = !isMain && readRemaps(callSite, remaps);
  const std::size_t call = isMain ? kNoCall : beginCall(id, callSite, remaps);
  if (!isMain) applyModel(id, callSite, remaps, autoremap);
  for (const auto& [name, r] : remaps)
    if (!r.isLiteral) passOn(r.parentKey);
  const DefinitionCompiler* compiler = findDefinitionCompiler(def->tag);
  reached_.insert(def);
  stack_.push_back(id);
  const std::size_t errorsBefore = diag_.size();
  if (!isMain) {
    pushScope(std::string(path), std::move(remaps), autoremap);
    scopes_.back().call = call;
  }
  const NodeSpec* spec = (*compiler)(*def, callSite, path, *this);
  if (!isMain) popScope();
  stack_.pop_back();
  if (call != kNoCall && diag_.size() != errorsBefore) calls_[call].errorsInside = true;
  if (spec) data_->definitions.emplace(id, spec);
  return spec;
}

// A call site's remaps: its letter-initial attributes other than the reserved ones, each a
// `{key}` of the caller's scope or a literal. Returns whether it sets `_autoremap`.
bool Builder::readRemaps(const NodeDef& callSite, std::map<std::string, Remap>& remaps) {
  bool autoremap = false;
  for (const auto& a : callSite.attributes) {
    if (a.name == "_autoremap") {
      autoremap = a.value == "true" || a.value == "1";
      continue;
    }
    if (isReservedAttribute(a.name) || !isPortName(a.name)) continue;
    Remap r;
    r.where = a.where;
    if (auto key = referencedKey(a.value, a.name))
      r.parentKey = std::string(*key);
    else
      r.literal = a.value, r.isLiteral = true;
    remaps[a.name] = r;
  }
  return autoremap;
}

// The record that reportUnusedRemaps checks the call's own remaps (before the model's defaults
// join them) against; kNoCall when the call gives none, so that calls without remaps (most)
// cost nothing.
std::size_t Builder::beginCall(const std::string& id, const NodeDef& callSite,
                               const std::map<std::string, Remap>& remaps) {
  if (remaps.empty()) return kNoCall;
  CallUse use;
  use.id = id;
  for (const auto& a : callSite.attributes)  // in the order written, for the order of errors
    if (remaps.count(a.name)) use.given.emplace_back(a.name, a.where);
  if (auto m = models_.find(id); m != models_.end())
    for (const auto& port : m->second->children)
      if (const AttributeDef* name = port.attribute("name")) use.declared.insert(name->value);
  calls_.push_back(std::move(use));
  return calls_.size() - 1;
}

// After the whole program, scripts included, is compiled: a remap that nothing in the called
// definition looked up, and that it does not declare, is a caller's mistake (usually a typo)
// that would otherwise leave the definition on its default. A deliberate difference from
// BT.CPP, which accepts any attribute on a <SubTree> (docs/trees.md).
void Builder::reportUnusedRemaps() {
  for (const CallUse& c : calls_) {
    if (c.errorsInside) continue;  // an unknown node or port may be where the remap is read
    std::set<std::string> takes = c.used;
    takes.insert(c.declared.begin(), c.declared.end());
    for (const auto& [name, where] : c.given) {
      if (takes.count(name)) continue;
      std::vector<std::string> others;  // a name the call gives already is no suggestion
      std::string list;
      for (const auto& t : takes) {
        list += (list.empty() ? "" : ", ") + t;
        if (std::none_of(c.given.begin(), c.given.end(),
                         [&](const auto& g) { return g.first == t; }))
          others.push_back(t);
      }
      std::string hint = didYouMean(name, others);
      if (hint.empty()) hint = list.empty() ? c.id + " uses no keys" : c.id + " uses: " + list;
      diag_.error(
          where,
          "<SubTree ID=\"" + c.id + "\"> remaps '" + name + "', which " + c.id + " does not use",
          hint);
    }
  }
  calls_.clear();
}

// TreeNodesModel SubTree entries: defaults for absent ports, and mandatory ports.
void Builder::applyModel(const std::string& id, const NodeDef& callSite,
                         std::map<std::string, Remap>& remaps, bool autoremap) {
  auto it = models_.find(id);
  if (it == models_.end() || autoremap) return;
  for (const auto& port : it->second->children) {
    std::string name = port.attributeOr("name");
    if (name.empty() || remaps.count(name)) continue;
    const AttributeDef* def = port.attribute("default");
    if (!def) {
      diag_.error(callSite.where,
                  "<SubTree ID=\"" + id + "\"> is missing the mandatory port '" + name + "'",
                  "declared in the TreeNodesModel at " + port.where.str());
      continue;
    }
    Remap r;
    r.where = def->where;
    if (auto key = referencedKey(def->value, name))
      r.parentKey = std::string(*key);
    else
      r.literal = def->value, r.isLiteral = true;
    remaps[name] = r;
  }
}

}  // namespace libero
