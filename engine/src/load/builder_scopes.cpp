// The builder's blackboard scopes: which slot a key names from where it is written (remaps,
// _autoremap, world/team/robot entries, literals), with type checks.
#include "load/builder_impl.hpp"

#include <algorithm>

namespace libero {

namespace {

// The size a by-slot table grows to so that it holds `slot`: at least doubled, since a build
// adds slots one at a time (growing by one each time was 2% of building a 10,000-node tree).
std::size_t grownSize(SlotId slot, std::size_t schemaSize) {
  return std::max<std::size_t>({std::size_t{slot} + 1, schemaSize, 2 * std::size_t{slot}, 64});
}

}  // namespace

void Builder::pushScope(const std::string& prefix, std::map<std::string, Remap> remaps,
                        bool autoremap) {
  scopes_.push_back({prefix, std::move(remaps), autoremap, {}, kNoCall});
}

void Builder::popScope() { scopes_.pop_back(); }

void Builder::declareArgument(const std::string& name) {
  if (const std::size_t call = scopes_.back().call; call != kNoCall)
    calls_[call].declared.insert(name);
}

// A name looked up in the scope of a call with remaps: what the call's remaps are checked
// against (reportUnusedRemaps).
void Builder::noteUse(const ScopeFrame& frame, const std::string& name) {
  if (frame.call != kNoCall) calls_[frame.call].used.insert(name);
}

// A key remap of a call made in the current scope (`where="{target}"`) uses `target` here as
// resolve would, whether or not the called definition reads `where`: if it does not, that is the
// inner call's mistake, reported there once, and not again as an unused `target` of every call
// around it. The walk of resolve, noting the names it passes and declaring nothing.
void Builder::passOn(std::string_view key) {
  for (std::size_t level = scopes_.size() - 1; level > 0 && !key.empty() && key[0] != '@';) {
    const ScopeFrame& f = scopes_[level];
    const std::string name(key);
    if (f.locals.count(name)) return;
    auto r = f.remaps.find(name);
    if (r == f.remaps.end()) {
      const SlotId global = schema_.find(key);
      if (global != kNoSlot && schema_.info(global).scope <= Scope::Robot) return;
    }
    noteUse(f, name);
    if (r != f.remaps.end() && r->second.isLiteral) return;
    if (r != f.remaps.end()) {
      key = r->second.parentKey;
    } else if (!f.autoremap || key[0] == '_') {
      return;
    }
    --level;
  }
}

SlotId Builder::declareChecked(std::string_view qualified, ValueType type, Scope scope,
                               const SourceLocation& where) {
  SlotId id = schema_.declare(qualified, type, scope);
  if (id == kNoSlot) {
    SlotId existing = schema_.find(qualified);
    const bool known = existing < firstUse_.size() && firstUse_[existing];
    const std::string first = known ? firstUse_[existing]->str() : std::string();
    const ValueType declared = schema_.info(existing).type;
    // A definition called from several places clashes in the entry of each call: one mistake in
    // the file (the same use, first declaration and types), reported once.
    const std::string clash = where.str() + " " + first + " " + std::string(toString(type)) + " " +
                              std::string(toString(declared));
    if (reportedClashes_.insert(clash).second)
      diag_.error(where,
                  "blackboard entry '" + std::string(qualified) + "' is used here as " +
                      std::string(toString(type)) + " but it is a " +
                      std::string(toString(declared)) + " entry",
                  known ? "first declared at " + first : std::string());
    return kNoSlot;
  }
  // Indexed by slot: a map node per bound key was a large part of the build.
  if (id >= firstUse_.size()) firstUse_.resize(grownSize(id, schema_.size()));
  if (!firstUse_[id]) firstUse_[id] = where;
  return id;
}

SlotId Builder::resolve(std::size_t level, std::string_view key, ValueType type,
                        const SourceLocation& where, bool create) {
  if (!key.empty() && key[0] == '@') {
    level = 0;
    key.remove_prefix(1);
  }
  while (true) {
    if (level == 0) {
      // declare keeps an existing key's scope: one hash lookup, not a find and a declare.
      return create ? declareChecked(key, type, Scope::Role, where) : schema_.find(key);
    }
    // Views until here: the main tree's keys (most of a program's) are never copied.
    const ScopeFrame& f = scopes_[level];
    const std::string name(key);
    const std::string local = f.prefix + "/" + name;
    if (f.locals.count(name))
      return create ? declareChecked(local, type, Scope::Subtree, where) : schema_.find(local);
    auto r = f.remaps.find(name);
    // World, team and robot entries are visible from every scope (a deliberate difference
    // from BT.CPP, where nothing crosses a subtree boundary unremapped; docs/trees.md).
    if (r == f.remaps.end()) {
      SlotId global = schema_.find(key);
      if (global != kNoSlot && schema_.info(global).scope <= Scope::Robot)
        return create ? declareChecked(key, type, schema_.info(global).scope, where) : global;
    }
    noteUse(f, name);
    if (r != f.remaps.end()) {
      if (!r->second.isLiteral) {
        key = r->second.parentKey;  // lives in the frame as long as the build
        if (!key.empty() && key[0] == '@') {
          level = 0;
          key.remove_prefix(1);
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
SlotId Builder::literalSlot(const std::string& local, const Remap& remap, ValueType type,
                            const SourceLocation& where) {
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
    // Once, at its first typed use: every other use of the literal meets the same mistake.
    if (reportedLiterals_.insert(remap.where.str()).second) {
      const std::string form = literalForm(t);
      diag_.error(remap.where, "'" + remap.literal + "' is not a valid " + std::string(toString(t)),
                  (form.empty() ? std::string() : form + "; ") + "it is used as " +
                      std::string(toString(t)) + " at " + where.str());
    }
    return kNoSlot;
  }
  SlotId id = declareChecked(local, t, Scope::Subtree, where);
  if (id != kNoSlot) schema_.setInitial(id, std::move(*v));
  return id;
}

SlotId Builder::key(std::string_view k, ValueType type, const SourceLocation& where) {
  const SlotId slot = resolve(scopes_.size() - 1, k, type, where, true);
  markReferenced(slot);
  return slot;
}

void Builder::markReferenced(SlotId slot) {
  if (slot == kNoSlot) return;
  if (slot >= referenced_.size()) referenced_.resize(grownSize(slot, schema_.size()));
  referenced_[slot] = true;
}

SlotId Builder::localKey(const std::string& k, ValueType type, const SourceLocation& where) {
  ScopeFrame& f = scopes_.back();
  if (scopes_.size() > 1) f.locals.insert(k);
  return declareChecked(f.prefix.empty() ? k : f.prefix + "/" + k, type,
                        scopes_.size() == 1 ? Scope::Role : Scope::Subtree, where);
}

}  // namespace libero
