// BlackboardSchema: one slot per key, stable ids, type rules
// (engine/include/libero/blackboard.hpp).
#include <catch2/catch.hpp>
#include <libero/blackboard.hpp>

#include <string>
#include <vector>

using namespace libero;

TEST_CASE("A key keeps its slot as the schema grows past many rehashes", "[load][blackboard]") {
  BlackboardSchema schema;
  std::vector<SlotId> ids;
  for (int i = 0; i < 20000; ++i)
    ids.push_back(schema.declare("Main/Sequence#" + std::to_string(i) + "/in", ValueType::Double,
                                 Scope::Subtree));
  REQUIRE(schema.size() == 20000);
  for (int i = 0; i < 20000; ++i) {
    const std::string key = "Main/Sequence#" + std::to_string(i) + "/in";
    REQUIRE(ids[static_cast<std::size_t>(i)] == static_cast<SlotId>(i));
    REQUIRE(schema.find(key) == ids[static_cast<std::size_t>(i)]);
    REQUIRE(schema.declare(key, ValueType::Double, Scope::Subtree) ==
            ids[static_cast<std::size_t>(i)]);
    REQUIRE(schema.key(ids[static_cast<std::size_t>(i)]) == key);
  }
  CHECK(schema.size() == 20000);
  CHECK(schema.find("Main/Sequence#20000/in") == kNoSlot);
  CHECK(schema.find("") == kNoSlot);
}

TEST_CASE("An empty schema finds nothing; reserve keeps every id", "[load][blackboard]") {
  BlackboardSchema schema;
  CHECK(schema.find("ball") == kNoSlot);
  const SlotId ball = schema.declare("ball", ValueType::Vec2, Scope::World);
  schema.reserve(5000);
  CHECK(schema.find("ball") == ball);
  const SlotId goal = schema.declare("goal", ValueType::Vec2, Scope::World);
  CHECK(goal == ball + 1);
  CHECK(schema.find("goal") == goal);
  const BlackboardSchema copy = schema;  // the reloader builds against a copy
  CHECK(copy.find("goal") == goal);
  CHECK(copy.find("ball") == ball);
}

TEST_CASE("A second type for a key is refused; a weak entry takes the first strong type",
          "[load][blackboard]") {
  BlackboardSchema schema;
  const SlotId n = schema.declare("n", ValueType::Int, Scope::Role);
  CHECK(schema.declare("n", ValueType::Double, Scope::Role) == kNoSlot);
  CHECK(schema.declare("n", ValueType::Any, Scope::Role) == n);
  const SlotId w = schema.declare("w", ValueType::Any, Scope::Role);
  CHECK(schema.declare("w", ValueType::String, Scope::Role) == w);
  CHECK(schema.info(w).type == ValueType::String);
  CHECK(schema.declare("w", ValueType::Bool, Scope::Role) == kNoSlot);
}

TEST_CASE("Initial values: only the slots given one have one; extend copies new and changed ones",
          "[load][blackboard]") {
  BlackboardSchema schema;
  const SlotId speed = schema.declare("speed", ValueType::Double, Scope::Subtree);
  const SlotId plain = schema.declare("plain", ValueType::Int, Scope::Role);
  schema.setInitial(speed, 0.5);
  CHECK(std::get<double>(schema.initial(speed)) == 0.5);
  CHECK(std::holds_alternative<std::monostate>(schema.initial(plain)));

  // A reload builds against a copy: it changes one initial value, gives another slot its first,
  // and adds a slot with one.
  BlackboardSchema grown = schema;
  grown.setInitial(speed, 0.7);
  grown.setInitial(plain, std::int64_t{3});
  const SlotId added = grown.declare("added", ValueType::String, Scope::Subtree);
  grown.setInitial(added, std::string("far"));
  CHECK(std::get<double>(schema.initial(speed)) == 0.5);  // the copy is its own

  const std::vector<SlotId> changed = schema.changedIn(grown);
  CHECK(changed == std::vector<SlotId>{speed, plain});
  schema.extend(grown, changed);
  CHECK(std::get<double>(schema.initial(speed)) == 0.7);
  CHECK(std::get<std::int64_t>(schema.initial(plain)) == 3);
  REQUIRE(schema.find("added") == added);
  CHECK(std::get<std::string>(schema.initial(added)) == "far");
  Blackboard board(schema);
  CHECK(std::get<double>(board.value(speed)) == 0.7);
  CHECK(std::get<std::string>(board.value(added)) == "far");
}
