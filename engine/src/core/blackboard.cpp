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

SlotId BlackboardSchema::declare(const std::string& key, ValueType type, Scope scope) {
  // One hash for a new key and for a known one (the builder declares every bound port).
  auto [it, inserted] = byKey_.try_emplace(key, static_cast<SlotId>(slots_.size()));
  if (inserted) {
    slots_.push_back({key, type, scope, {}});
    return it->second;
  }
  SlotInfo& s = slots_[it->second];
  if (type == ValueType::Any || s.type == type) return it->second;
  if (s.type == ValueType::Any) {  // a weak entry takes the first strong type asked of it
    s.type = type;
    return it->second;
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
  for (std::size_t i = slots_.size(); i < grown.slots_.size(); ++i) {
    slots_.push_back(grown.slots_[i]);
    byKey_.emplace(slots_.back().key, static_cast<SlotId>(i));
  }
}

SlotId BlackboardSchema::find(const std::string& key) const {
  auto it = byKey_.find(key);
  return it == byKey_.end() ? kNoSlot : it->second;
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
  for (std::size_t i = old; i < values_.size(); ++i) values_[i] = schema_->info(static_cast<SlotId>(i)).initial;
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
