#pragma once
#include <libero/types.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace libero {

// Where a blackboard entry lives. The scope decides what survives a role swap: world, team and
// robot entries stay; role and subtree entries are reset when the root changes.
enum class Scope : std::uint8_t { World, Team, Robot, Role, Subtree };
std::string_view toString(Scope s);

using SlotId = std::uint32_t;
inline constexpr SlotId kNoSlot = ~SlotId{0};

// 8 bytes: a big tree has about two slots a node, and a std::string key made a slot 40 bytes.
struct SlotInfo {
  // The key's characters in the schema's key text (BlackboardSchema::key).
  std::uint32_t keyAt = 0;
  std::uint16_t keySize : 15 = 0;
  // Whether the slot has a value after a reset (BlackboardSchema::initial). Few slots have one
  // (a literal remap): a Value in every slot doubled the schema of a big tree, and an index into
  // the initial values made every slot a third bigger. (15 bits: keys are at most 32767 long.)
  std::uint16_t hasInitial : 1 = 0;
  ValueType type = ValueType::Any;  // Any: weakly typed, takes the type of its first write
  Scope scope = Scope::Role;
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
  // How many times a weak slot was made strong: a blackboard re-types its slots when it changes.
  std::uint32_t strengthened() const { return strengthened_; }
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
  std::string keys_;                            // every key's characters, one after the other
  std::unordered_map<SlotId, Value> initials_;  // of the slots with hasInitial
  std::uint32_t strengthened_ = 0;
  // key -> slot: open addressing with linear probing over a power-of-two table. An entry is
  // the key hash's top 8 bits over slot + 1 in the low 24 (0: empty); keys are compared in
  // slots_ only when the 8 bits match. A build declares a slot for every bound port: with
  // std::unordered_map, the node chasing and the modulo of each lookup were a fifth of
  // building a 10,000-node tree; then with 8-byte entries at most half full, the table of that
  // tree (512 KB) did not stay in the cache, and each declare was a cache miss (13% of the
  // load's time, perf). Four bytes at most two thirds full: 128 KB.
  std::vector<std::uint32_t> index_;
};

static_assert(sizeof(SlotInfo) == 8);

// One robot's blackboard. A slot's value is kept by its type: a double entry takes 8 bytes, not
// a 40-byte Value (a big tree has about two slots a node, and Values were a fifth of a robot's
// memory for it). Each slot has a write counter (for SkipUnlessUpdated-style nodes and traces).
// Reads and writes do no allocation once a string slot has reached its capacity.
//
// The storage of a slot follows the schema's type (sync): a strongly typed entry gets a cell of
// its type, a weak (Any) entry a Value. When a reload makes a weak entry strong, the entry moves
// to a cell of the new type, with its value if it has that type (a value of another type is
// dropped: the entry reads as never written until it is written again).
class Blackboard {
 public:
  explicit Blackboard(const BlackboardSchema& schema);

  // Adds storage for the slots the schema gained, and re-types the weak slots it made strong
  // (between ticks only); cheap when it changed nothing.
  void sync();
  // Resets every slot of the given scope to its initial value (a role swap resets Role and
  // Subtree).
  void resetScope(Scope scope);

  const BlackboardSchema& schema() const { return *schema_; }
  bool has(SlotId id) const {
    const std::uint32_t a = at_[id];
    return typeBits(a) == 0 ? !std::holds_alternative<std::monostate>(anys_[index(a)])
                            : (a & kSet) != 0;
  }
  // The type of the value the entry holds (Any when it holds none).
  ValueType typeAt(SlotId id) const;
  // A copy of the value (a string is copied): for reports, probes and tests.
  Value value(SlotId id) const;
  // The value into `out`, reusing the capacity of a string `out` already holds (no allocation in
  // a tick); `out` is emptied when the entry holds none.
  void read(SlotId id, Value& out) const;
  // Whether the entry holds a value equal to `v` (an empty entry equals an empty Value).
  bool holds(SlotId id, const Value& v) const;
  std::uint32_t writeCount(SlotId id) const { return writes_[id]; }
  // Calls f with a const reference to the entry's value (std::monostate when it holds none), as
  // std::visit does with a Value; no copy is made.
  template <class F>
  decltype(auto) visit(SlotId id, F&& f) const;

  // The value when the entry holds a T, else null.
  template <class T>
  const T* get(SlotId id) const {
    const std::uint32_t a = at_[id];
    if ((a >> kTypeShift) == (kSet >> kTypeShift | tagOf<T>())) return &cells<T>()[index(a)].v;
    if (typeBits(a) == 0) return std::get_if<T>(&anys_[index(a)]);
    return nullptr;
  }

  // Writes a T. A strongly typed entry takes only its own type (the builder checks every port
  // against it); another type throws std::invalid_argument naming the key.
  template <class T>
  void set(SlotId id, T&& v) {
    using D = std::decay_t<T>;
    static_assert(tagOf<D>() != 0,
                  "a blackboard holds bool, std::int64_t, double, std::string, Vec2 or Pose2");
    std::uint32_t& a = at_[id];
    if (typeBits(a) == tagOf<D>()) {
      cells<D>()[index(a)].v = std::forward<T>(v);  // reuses a string's capacity
      a |= kSet;
    } else if (typeBits(a) == 0) {
      Value& slot = anys_[index(a)];
      if (D* existing = std::get_if<D>(&slot))
        *existing = std::forward<T>(v);
      else
        slot = D(std::forward<T>(v));
    } else {
      throwTypeClash(id, static_cast<ValueType>(tagOf<D>()));
    }
    ++writes_[id];
  }
  // Writes any value; an empty one empties the entry.
  void setValue(SlotId id, const Value& v);

 private:
  template <class T>
  struct Cell {
    T v;  // a struct, so that bool cells are not a std::vector<bool>
  };
  // A slot's place: bit 31 set when a typed cell holds a value, bits 28-30 the cell's type (the
  // Value index of its type; 0: a Value), bits 0-27 the index among the cells of that type.
  static constexpr std::uint32_t kSet = 1u << 31, kTypeShift = 28, kIndexMask = (1u << 28) - 1;
  static std::uint32_t typeBits(std::uint32_t a) { return (a >> kTypeShift) & 7; }
  static std::uint32_t index(std::uint32_t a) { return a & kIndexMask; }
  template <class T>
  static constexpr std::uint32_t tagOf() {
    if constexpr (std::is_same_v<T, bool>) return 1;
    if constexpr (std::is_same_v<T, std::int64_t>) return 2;
    if constexpr (std::is_same_v<T, double>) return 3;
    if constexpr (std::is_same_v<T, std::string>) return 4;
    if constexpr (std::is_same_v<T, Vec2>) return 5;
    if constexpr (std::is_same_v<T, Pose2>) return 6;
    return 0;
  }
  template <class T>
  std::vector<Cell<T>>& cells() {
    return std::get<std::vector<Cell<T>>>(cells_);
  }
  template <class T>
  const std::vector<Cell<T>>& cells() const {
    return std::get<std::vector<Cell<T>>>(cells_);
  }
  void assign(SlotId id, const Value& v);     // setValue without counting a write
  std::uint32_t newCell(std::uint32_t type);  // a default cell of `type`: its place word
  void retype();
  [[noreturn]] void throwTypeClash(SlotId id, ValueType written) const;

  const BlackboardSchema* schema_;
  std::vector<std::uint32_t> at_;  // per slot
  std::vector<std::uint32_t> writes_;
  std::tuple<std::vector<Cell<bool>>, std::vector<Cell<std::int64_t>>, std::vector<Cell<double>>,
             std::vector<Cell<std::string>>, std::vector<Cell<Vec2>>, std::vector<Cell<Pose2>>>
      cells_;
  std::vector<Value> anys_;
  std::uint32_t strengthenedSeen_ = 0;  // the schema's strengthened() when last re-typed
};

template <class F>
inline decltype(auto) Blackboard::visit(SlotId id, F&& f) const {
  const std::uint32_t a = at_[id];
  const bool set = (a & kSet) != 0;
  const std::uint32_t i = index(a);
  switch (typeBits(a)) {
    case 1: return set ? f(cells<bool>()[i].v) : f(std::monostate{});
    case 2: return set ? f(cells<std::int64_t>()[i].v) : f(std::monostate{});
    case 3: return set ? f(cells<double>()[i].v) : f(std::monostate{});
    case 4: return set ? f(cells<std::string>()[i].v) : f(std::monostate{});
    case 5: return set ? f(cells<Vec2>()[i].v) : f(std::monostate{});
    case 6: return set ? f(cells<Pose2>()[i].v) : f(std::monostate{});
    default: return std::visit(f, anys_[i]);
  }
}

}  // namespace libero
