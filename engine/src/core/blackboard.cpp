#include <libero/blackboard.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <stdexcept>
#include <utility>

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
constexpr std::uint32_t kSlotBits = 24, kSlotMask = (1u << kSlotBits) - 1;
std::uint64_t hashOf(std::string_view key) { return std::hash<std::string_view>{}(key); }
std::uint32_t tagOf(std::uint64_t hash) {
  return static_cast<std::uint32_t>(hash >> 56) << kSlotBits;
}
std::uint32_t entry(std::uint64_t hash, std::size_t slot) {
  return tagOf(hash) | static_cast<std::uint32_t>(slot + 1);
}
std::size_t slotOf(std::uint32_t e) { return (e & kSlotMask) - 1; }
// Places for `slots` keys, at most two thirds of them used: probes stay short (tags make most
// of a probe's steps a comparison of bytes in one cache line).
std::size_t tableSize(std::size_t slots) {
  std::size_t size = 64;
  while (2 * size < 3 * slots) size *= 2;
  return size;
}
const Value kEmpty;
}  // namespace

std::size_t BlackboardSchema::place(std::string_view key, std::uint64_t hash) const {
  const std::size_t mask = index_.size() - 1;
  for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
    const std::uint32_t e = index_[i];
    if (e == 0) return i;
    if ((e & ~kSlotMask) == tagOf(hash) && this->key(static_cast<SlotId>(slotOf(e))) == key)
      return i;
  }
}

// A table of `size` places (a power of two) holding every slot.
void BlackboardSchema::rehash(std::size_t size) {
  index_.assign(size, 0);
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const std::string_view k = key(static_cast<SlotId>(s));
    const std::uint64_t h = hashOf(k);
    index_[place(k, h)] = entry(h, s);
  }
}

SlotId BlackboardSchema::declare(std::string_view key, ValueType type, Scope scope) {
  // One probe for a new key and for a known one (the builder declares every bound port).
  if (2 * index_.size() < 3 * (slots_.size() + 1)) rehash(tableSize(slots_.size() + 1));
  const std::uint64_t h = hashOf(key);
  std::uint32_t& e = index_[place(key, h)];
  if (e == 0) {
    if (slots_.size() >= kSlotMask) throw std::length_error("more than 16M blackboard entries");
    if (key.size() > 0x7fff || keys_.size() + key.size() > 0xffffffffu)
      throw std::length_error("blackboard key too long: " + std::string(key.substr(0, 64)));
    e = entry(h, slots_.size());
    SlotInfo& slot = slots_.emplace_back();
    slot.keyAt = static_cast<std::uint32_t>(keys_.size());
    slot.keySize = static_cast<std::uint16_t>(key.size());
    keys_.append(key);
    slot.type = type;
    slot.scope = scope;
    return static_cast<SlotId>(slots_.size() - 1);
  }
  const auto id = static_cast<SlotId>(slotOf(e));
  SlotInfo& s = slots_[id];
  if (type == ValueType::Any || s.type == type) return id;
  if (s.type == ValueType::Any) {  // a weak entry takes the first strong type asked of it
    s.type = type;
    ++strengthened_;
    return id;
  }
  return kNoSlot;
}

std::vector<SlotId> BlackboardSchema::changedIn(const BlackboardSchema& grown) const {
  std::vector<SlotId> changed;
  for (std::size_t i = 0; i < slots_.size() && i < grown.slots_.size(); ++i) {
    const SlotInfo &a = slots_[i], &b = grown.slots_[i];
    if (a.type != b.type || a.scope != b.scope ||
        initial(static_cast<SlotId>(i)) != grown.initial(static_cast<SlotId>(i)))
      changed.push_back(static_cast<SlotId>(i));
  }
  return changed;
}

void BlackboardSchema::extend(const BlackboardSchema& grown, const std::vector<SlotId>& changed) {
  auto take = [&](SlotId id) {
    if (slots_[id].type == ValueType::Any && grown.slots_[id].type != ValueType::Any)
      ++strengthened_;
    slots_[id] = grown.slots_[id];
    if (slots_[id].hasInitial)
      initials_[id] = grown.initial(id);
    else
      initials_.erase(id);
  };
  for (SlotId id : changed) take(id);
  const std::size_t known = slots_.size();
  slots_.resize(grown.slots_.size());
  for (std::size_t i = known; i < slots_.size(); ++i) take(static_cast<SlotId>(i));
  // `grown` is a copy of this schema that only grew: this schema's keys are its text's prefix.
  assert(grown.keys_.compare(0, keys_.size(), keys_) == 0);
  keys_.append(grown.keys_, keys_.size());
  if (grown.index_.size() > index_.size()) {
    index_ = grown.index_;  // the same keys with the same ids: its table is valid here
    return;
  }
  for (std::size_t i = known; i < slots_.size(); ++i) {
    const std::string_view k = key(static_cast<SlotId>(i));
    const std::uint64_t h = hashOf(k);
    index_[place(k, h)] = entry(h, i);
  }
}

const Value& BlackboardSchema::initial(SlotId id) const {
  return slots_[id].hasInitial ? initials_.find(id)->second : kEmpty;
}

void BlackboardSchema::setInitial(SlotId id, Value v) {
  slots_[id].hasInitial = 1;
  initials_[id] = std::move(v);
}

void BlackboardSchema::reserve(std::size_t more) {
  slots_.reserve(slots_.size() + more);
  keys_.reserve(keys_.size() + 8 * more);  // a guess: short keys are the many
  const std::size_t size = tableSize(slots_.size() + more);
  if (size > index_.size()) rehash(size);
}

SlotId BlackboardSchema::find(std::string_view key) const {
  if (index_.empty()) return kNoSlot;
  const std::uint32_t e = index_[place(key, hashOf(key))];
  return e == 0 ? kNoSlot : static_cast<SlotId>(slotOf(e));
}

std::vector<std::string> BlackboardSchema::keys() const {
  std::vector<std::string> out;
  out.reserve(slots_.size());
  for (SlotId id = 0; id < slots_.size(); ++id) out.emplace_back(key(id));
  return out;
}

Blackboard::Blackboard(const BlackboardSchema& schema) : schema_(&schema) { sync(); }

namespace {

// Room for `needed` elements: exactly that many on a blackboard's first sync, so that a big
// tree's board has no slack; half as many again later (a reload adding a few keys at a time
// must not copy the whole array at every swap).
template <class V>
void makeRoom(V& v, std::size_t needed) {
  if (needed <= v.capacity()) return;
  v.reserve(v.empty() ? needed : std::max(needed, v.capacity() + v.capacity() / 2));
}

}  // namespace

std::uint32_t Blackboard::newCell(std::uint32_t type) {
  std::size_t at = 0;
  auto place = [&](auto& cells) {
    if (tagOf<decltype(cells[0].v)>() != type) return;
    at = cells.size();
    cells.emplace_back();
  };
  std::apply([&](auto&... v) { (place(v), ...); }, cells_);
  if (type == 0) {
    at = anys_.size();
    anys_.emplace_back();
  }
  assert(at <= kIndexMask);
  return type << kTypeShift | static_cast<std::uint32_t>(at);
}

void Blackboard::retype() {
  strengthenedSeen_ = schema_->strengthened();
  for (std::size_t i = 0; i < at_.size(); ++i) {
    const auto id = static_cast<SlotId>(i);
    const auto type = static_cast<std::uint32_t>(schema_->info(id).type);
    if (typeBits(at_[i]) != 0 || type == 0) continue;
    Value& weak = anys_[index(at_[i])];
    Value held = std::move(weak);
    weak.emplace<std::monostate>();
    at_[i] = newCell(type);
    if (static_cast<std::uint32_t>(held.index()) == type) assign(id, held);  // else dropped
  }
}

void Blackboard::sync() {
  const std::size_t old = at_.size(), n = schema_->size();
  if (schema_->strengthened() != strengthenedSeen_) retype();
  if (old == n) return;
  std::array<std::size_t, 7> more{};
  for (std::size_t s = old; s < n; ++s)
    ++more[static_cast<std::size_t>(schema_->info(static_cast<SlotId>(s)).type)];
  makeRoom(at_, n);
  makeRoom(writes_, n);
  makeRoom(anys_, anys_.size() + more[0]);
  std::apply([&](auto&... v) { (makeRoom(v, v.size() + more[tagOf<decltype(v[0].v)>()]), ...); },
             cells_);
  for (std::size_t s = old; s < n; ++s) {
    const auto id = static_cast<SlotId>(s);
    at_.push_back(newCell(static_cast<std::uint32_t>(schema_->info(id).type)));
    writes_.push_back(0);
    assign(id, schema_->initial(id));
  }
}

void Blackboard::resetScope(Scope scope) {
  for (std::size_t i = 0; i < at_.size(); ++i) {
    const auto id = static_cast<SlotId>(i);
    if (schema_->info(id).scope == scope) {
      assign(id, schema_->initial(id));
      ++writes_[i];
    }
  }
}

ValueType Blackboard::typeAt(SlotId id) const {
  const std::uint32_t a = at_[id];
  if (typeBits(a) == 0) return typeOf(anys_[index(a)]);
  return (a & kSet) ? static_cast<ValueType>(typeBits(a)) : ValueType::Any;
}

Value Blackboard::value(SlotId id) const {
  return visit(id, [](const auto& v) { return Value(v); });
}

void Blackboard::read(SlotId id, Value& out) const {
  visit(id, [&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if (T* existing = std::get_if<T>(&out))
      *existing = v;  // reuses a string's capacity
    else
      out = v;
  });
}

bool Blackboard::holds(SlotId id, const Value& v) const {
  return visit(id, [&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    const T* other = std::get_if<T>(&v);
    return other && *other == x;
  });
}

void Blackboard::assign(SlotId id, const Value& v) {
  std::uint32_t& a = at_[id];
  if (typeBits(a) == 0) {
    anys_[index(a)] = v;
    return;
  }
  if (std::holds_alternative<std::monostate>(v)) {
    a &= ~kSet;
    return;
  }
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (!std::is_same_v<T, std::monostate>) {
          if (typeBits(a) != tagOf<T>()) throwTypeClash(id, static_cast<ValueType>(tagOf<T>()));
          cells<T>()[index(a)].v = x;
          a |= kSet;
        }
      },
      v);
}

void Blackboard::setValue(SlotId id, const Value& v) {
  assign(id, v);
  ++writes_[id];
}

void Blackboard::throwTypeClash(SlotId id, ValueType written) const {
  throw std::invalid_argument("blackboard entry '" + std::string(schema_->key(id)) + "' holds " +
                              std::string(toString(schema_->info(id).type)) + " values, not " +
                              std::string(toString(written)));
}

}  // namespace libero
