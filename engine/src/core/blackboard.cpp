#include <libero/blackboard.hpp>

namespace libero {

std::string_view toString(Scope s) {
  switch (s) {
    case Scope::World: return "world";
    case Scope::Team: return "team";
    case Scope::Robot: return "robot";
    case Scope::Role: return "role";
    case Scope::Subtree: return "subtree";
  }
  return "?";
}

namespace {
std::uint64_t hashOf(std::string_view key) { return std::hash<std::string_view>{}(key); }
std::uint32_t tagOf(std::uint64_t hash) { return static_cast<std::uint32_t>(hash >> 32); }
// Places for `slots` keys, at most half of them used: probes stay short.
std::size_t tableSize(std::size_t slots) {
  std::size_t size = 64;
  while (size < 2 * slots) size *= 2;
  return size;
}
}  // namespace

std::size_t BlackboardSchema::place(std::string_view key, std::uint64_t hash) const {
  const std::size_t mask = index_.size() - 1;
  for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
    const std::uint64_t e = index_[i];
    if (e == 0) return i;
    if (static_cast<std::uint32_t>(e >> 32) == tagOf(hash) &&
        slots_[static_cast<std::uint32_t>(e) - 1].key == key)
      return i;
  }
}

// A table of `size` places (a power of two) holding every slot.
void BlackboardSchema::rehash(std::size_t size) {
  index_.assign(size, 0);
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const std::uint64_t h = hashOf(slots_[s].key);
    index_[place(slots_[s].key, h)] = std::uint64_t{tagOf(h)} << 32 | (s + 1);
  }
}

SlotId BlackboardSchema::declare(std::string_view key, ValueType type, Scope scope) {
  // One probe for a new key and for a known one (the builder declares every bound port).
  if (2 * (slots_.size() + 1) > index_.size()) rehash(tableSize(slots_.size() + 1));
  const std::uint64_t h = hashOf(key);
  std::uint64_t& e = index_[place(key, h)];
  if (e == 0) {
    e = std::uint64_t{tagOf(h)} << 32 | (slots_.size() + 1);
    slots_.push_back({std::string(key), type, scope, {}});
    return static_cast<SlotId>(slots_.size() - 1);
  }
  const auto id = static_cast<SlotId>(static_cast<std::uint32_t>(e) - 1);
  SlotInfo& s = slots_[id];
  if (type == ValueType::Any || s.type == type) return id;
  if (s.type == ValueType::Any) {  // a weak entry takes the first strong type asked of it
    s.type = type;
    return id;
  }
  return kNoSlot;
}

std::vector<SlotId> BlackboardSchema::changedIn(const BlackboardSchema& grown) const {
  std::vector<SlotId> changed;
  for (std::size_t i = 0; i < slots_.size() && i < grown.slots_.size(); ++i) {
    const SlotInfo &a = slots_[i], &b = grown.slots_[i];
    if (a.type != b.type || a.scope != b.scope || a.initial != b.initial)
      changed.push_back(static_cast<SlotId>(i));
  }
  return changed;
}

void BlackboardSchema::extend(const BlackboardSchema& grown, const std::vector<SlotId>& changed) {
  for (SlotId id : changed) slots_[id] = grown.slots_[id];
  const std::size_t known = slots_.size();
  for (std::size_t i = known; i < grown.slots_.size(); ++i) slots_.push_back(grown.slots_[i]);
  if (grown.index_.size() > index_.size()) {
    index_ = grown.index_;  // the same keys with the same ids: its table is valid here
    return;
  }
  for (std::size_t i = known; i < slots_.size(); ++i) {
    const std::uint64_t h = hashOf(slots_[i].key);
    index_[place(slots_[i].key, h)] = std::uint64_t{tagOf(h)} << 32 | (i + 1);
  }
}

void BlackboardSchema::reserve(std::size_t more) {
  slots_.reserve(slots_.size() + more);
  const std::size_t size = tableSize(slots_.size() + more);
  if (size > index_.size()) rehash(size);
}

SlotId BlackboardSchema::find(std::string_view key) const {
  if (index_.empty()) return kNoSlot;
  const std::uint64_t e = index_[place(key, hashOf(key))];
  return e == 0 ? kNoSlot : static_cast<SlotId>(static_cast<std::uint32_t>(e) - 1);
}

std::vector<std::string> BlackboardSchema::keys() const {
  std::vector<std::string> out;
  out.reserve(slots_.size());
  for (const auto& s : slots_) out.push_back(s.key);
  return out;
}

Blackboard::Blackboard(const BlackboardSchema& schema) : schema_(&schema) { sync(); }

void Blackboard::sync() {
  std::size_t old = values_.size();
  values_.resize(schema_->size());
  writes_.resize(schema_->size(), 0);
  for (std::size_t i = old; i < values_.size(); ++i)
    values_[i] = schema_->info(static_cast<SlotId>(i)).initial;
}

void Blackboard::resetScope(Scope scope) {
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const SlotInfo& s = schema_->info(static_cast<SlotId>(i));
    if (s.scope == scope) {
      values_[i] = s.initial;
      ++writes_[i];
    }
  }
}

void Blackboard::setValue(SlotId id, const Value& v) {
  values_[id] = v;
  ++writes_[id];
}

}  // namespace libero
