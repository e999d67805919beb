#pragma once
#include <libero/types.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace libero {

// Where a blackboard entry lives. The scope decides what survives a role swap: world, team and
// robot entries stay; role and subtree entries are reset when the root changes.
enum class Scope : std::uint8_t { World, Team, Robot, Role, Subtree };
std::string_view toString(Scope s);

using SlotId = std::uint32_t;
inline constexpr SlotId kNoSlot = ~SlotId{0};

// 12 bytes: a big tree has about two slots a node, and a std::string key made a slot 40 bytes.
struct SlotInfo {
  // The key's characters in the schema's key text (BlackboardSchema::key).
  std::uint32_t keyAt = 0;
  std::uint16_t keySize = 0;
  ValueType type = ValueType::Any;  // Any: weakly typed, takes the type of its first write
  Scope scope = Scope::Role;
  // 1 + where its value after a reset is in the schema's initial values; 0: empty. Few slots
  // have one (a literal remap): a Value in every slot doubled the schema of a big tree.
  std::uint32_t initial = 0;
};

// The names and types of one robot's blackboard entries. Programs resolve their keys against it
// when they are built, so a tick never looks up a string. It only grows: a reload or a role swap
// that introduces new keys appends slots and every existing SlotId stays valid.
class BlackboardSchema {
 public:
  // The slot for key, created with the given type and scope if it does not exist yet.
  // Returns kNoSlot if the key exists with a different strong type (a type clash).
  SlotId declare(std::string_view key, ValueType type, Scope scope);
  SlotId find(std::string_view key) const;  // kNoSlot when absent
  // Room for `more` slots beyond the current ones (a builder about to declare many).
  void reserve(std::size_t more);
  const SlotInfo& info(SlotId id) const { return slots_[id]; }
  // The fully qualified key: "ball_distance", or "Main/Approach/target" for subtree keys. The
  // view holds until the next declare.
  std::string_view key(SlotId id) const {
    return std::string_view(keys_).substr(slots_[id].keyAt, slots_[id].keySize);
  }
  // The slot's value after a reset: empty unless a default or a literal remap gave one.
  const Value& initial(SlotId id) const;
  void setInitial(SlotId id, Value v);
  std::size_t size() const { return slots_.size(); }
  std::vector<std::string> keys() const;
  // Hot reload, where `grown` is a copy of this schema that a build extended: the existing slots
  // it changed (a weak entry made strong, an initial value given), found off the loop thread...
  std::vector<SlotId> changedIn(const BlackboardSchema& grown) const;
  // ... and this schema made equal to `grown` by copying only its new and its changed slots.
  void extend(const BlackboardSchema& grown, const std::vector<SlotId>& changed);

 private:
  // Where key's slot is in index_, or the empty place where it would go.
  std::size_t place(std::string_view key, std::uint64_t hash) const;
  void rehash(std::size_t size);

  std::vector<SlotInfo> slots_;
  std::string keys_;  // every key's characters, one after the other
  std::vector<Value> initials_;
  // key -> slot: open addressing with linear probing over a power-of-two table. An entry is
  // the key hash's top 8 bits over slot + 1 in the low 24 (0: empty); keys are compared in
  // slots_ only when the 8 bits match. A build declares a slot for every bound port: with
  // std::unordered_map, the node chasing and the modulo of each lookup were a fifth of
  // building a 10,000-node tree; then with 8-byte entries at most half full, the table of that
  // tree (512 KB) did not stay in the cache, and each declare was a cache miss (13% of the
  // load's time, perf). Four bytes at most two thirds full: 128 KB.
  std::vector<std::uint32_t> index_;
};

// One robot's blackboard: a flat array of values indexed by SlotId, with a write counter per
// slot (for SkipUnlessUpdated-style nodes and traces). Reads and writes do no allocation once a
// string slot has reached its capacity.
class Blackboard {
 public:
  explicit Blackboard(const BlackboardSchema& schema);

  // Grows the value array after the schema gained slots (between ticks only).
  void sync();
  // Resets every slot of the given scope to its initial value (a role swap resets Role and
  // Subtree).
  void resetScope(Scope scope);

  const BlackboardSchema& schema() const { return *schema_; }
  const Value& value(SlotId id) const { return values_[id]; }
  bool has(SlotId id) const { return !std::holds_alternative<std::monostate>(values_[id]); }
  std::uint32_t writeCount(SlotId id) const { return writes_[id]; }

  template <class T>
  const T* get(SlotId id) const {
    return std::get_if<T>(&values_[id]);
  }

  template <class T>
  void set(SlotId id, T&& v) {
    using D = std::decay_t<T>;
    Value& slot = values_[id];
    if (D* existing = std::get_if<D>(&slot))
      *existing = std::forward<T>(v);  // reuses capacity
    else
      slot = D(std::forward<T>(v));
    ++writes_[id];
  }
  void setValue(SlotId id, const Value& v);

 private:
  const BlackboardSchema* schema_;
  std::vector<Value> values_;
  std::vector<std::uint32_t> writes_;
};

}  // namespace libero
