// Blackboard: values kept by their slot's type, weak entries, resets, copies without allocation
// (engine/include/libero/blackboard.hpp).
#include "support/heap_count.hpp"

#include <catch2/catch.hpp>
#include <libero/blackboard.hpp>

#include <stdexcept>
#include <string>

using namespace libero;

TEST_CASE("A typed entry holds its type only, and says so with the key", "[load][blackboard]") {
  BlackboardSchema schema;
  const SlotId speed = schema.declare("speed", ValueType::Double, Scope::Role);
  const SlotId name = schema.declare("name", ValueType::String, Scope::Role);
  Blackboard board(schema);
  CHECK_FALSE(board.has(speed));
  CHECK(board.get<double>(speed) == nullptr);
  CHECK(board.typeAt(speed) == ValueType::Any);

  board.set<double>(speed, 0.5);
  REQUIRE(board.get<double>(speed));
  CHECK(*board.get<double>(speed) == 0.5);
  CHECK(board.get<std::int64_t>(speed) == nullptr);
  CHECK(board.typeAt(speed) == ValueType::Double);
  CHECK(board.writeCount(speed) == 1);
  CHECK(board.holds(speed, 0.5));
  CHECK_FALSE(board.holds(speed, std::int64_t{0}));

  CHECK_THROWS_WITH(board.set<std::int64_t>(speed, 3),
                    "blackboard entry 'speed' holds double values, not int");
  CHECK_THROWS_AS(board.setValue(name, Value(1.0)), std::invalid_argument);
  CHECK(*board.get<double>(speed) == 0.5);  // a refused write changes nothing
  CHECK(board.writeCount(speed) == 1);

  board.setValue(speed, Value{});  // an empty value empties the entry
  CHECK_FALSE(board.has(speed));
  CHECK(board.holds(speed, Value{}));
  CHECK(board.writeCount(speed) == 2);
}

TEST_CASE("A weak entry takes any type until a reload makes it strong", "[load][blackboard]") {
  BlackboardSchema schema;
  const SlotId weak = schema.declare("weak", ValueType::Any, Scope::Role);
  const SlotId other = schema.declare("other", ValueType::Any, Scope::Role);
  Blackboard board(schema);
  board.set<std::string>(weak, "far");
  CHECK(board.typeAt(weak) == ValueType::String);
  board.set<std::int64_t>(weak, 4);
  CHECK(*board.get<std::int64_t>(weak) == 4);
  CHECK(board.get<std::string>(weak) == nullptr);
  board.set<std::string>(other, "text");

  // A reload's build makes both strong (through a copy of the schema) and adds an entry.
  BlackboardSchema grown = schema;
  REQUIRE(grown.declare("weak", ValueType::Int, Scope::Role) == weak);
  REQUIRE(grown.declare("other", ValueType::Double, Scope::Role) == other);
  const SlotId added = grown.declare("added", ValueType::Pose2, Scope::Role);
  schema.extend(grown, schema.changedIn(grown));
  board.sync();
  CHECK(*board.get<std::int64_t>(weak) == 4);  // a value of the new type survives
  CHECK_FALSE(board.has(other));               // one of another type cannot
  CHECK_THROWS_AS(board.set<std::string>(weak, "far"), std::invalid_argument);
  board.set<std::int64_t>(weak, 5);
  CHECK(board.value(weak) == Value(std::int64_t{5}));
  board.set<double>(other, 0.5);
  CHECK(*board.get<double>(other) == 0.5);
  board.set<Pose2>(added, Pose2{1, 2, 3});
  CHECK(board.get<Pose2>(added)->theta == 3);
}

TEST_CASE("A reset gives each entry of the scope its initial value, or empties it",
          "[load][blackboard]") {
  BlackboardSchema schema;
  const SlotId target = schema.declare("target", ValueType::Vec2, Scope::Role);
  const SlotId flag = schema.declare("flag", ValueType::Bool, Scope::Role);
  const SlotId pose = schema.declare("pose", ValueType::Pose2, Scope::Robot);
  schema.setInitial(target, Vec2(1, 2));
  Blackboard board(schema);
  CHECK(*board.get<Vec2>(target) == Vec2(1, 2));
  board.set<Vec2>(target, Vec2(3, 4));
  board.set<bool>(flag, true);
  board.set<Pose2>(pose, Pose2{1, 1, 0});

  board.resetScope(Scope::Role);
  CHECK(*board.get<Vec2>(target) == Vec2(1, 2));
  CHECK_FALSE(board.has(flag));
  CHECK(board.writeCount(flag) == 2);     // a reset counts as a write
  CHECK(board.get<Pose2>(pose)->x == 1);  // another scope keeps its value
}

TEST_CASE("Reading an entry into a Value reuses its string once it has the capacity",
          "[load][blackboard]") {
  BlackboardSchema schema;
  const SlotId text = schema.declare("text", ValueType::String, Scope::Role);
  const SlotId copy = schema.declare("copy", ValueType::String, Scope::Role);
  Blackboard board(schema);
  Value out = std::string(64, ' ');
  board.read(text, out);
  CHECK(std::holds_alternative<std::monostate>(out));  // never written

  board.set<std::string>(text, std::string(40, 'a'));
  out = std::string(64, ' ');
  board.setValue(copy, out);  // the target's string gets its capacity here
  test::HeapCount heap;
  board.read(text, out);
  board.setValue(copy, out);
  board.set(text, std::string("short"));  // short enough not to allocate
  CHECK(heap.allocations() == 0);
  CHECK(std::get<std::string>(out) == std::string(40, 'a'));
  CHECK(*board.get<std::string>(copy) == std::string(40, 'a'));
  CHECK(*board.get<std::string>(text) == "short");
}
