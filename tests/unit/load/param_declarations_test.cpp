// A parameter may be declared by several node kinds, but only identically: a kind tuned for
// one default or range must not silently run with another's (docs/parameters.md).
#include <catch2/catch.hpp>

#include "support/fixtures.hpp"

using namespace libero;

namespace {

class ReadsSpeed final : public SyncSkill {
 public:
  explicit ReadsSpeed(const NodeConfig& c) : SyncSkill(c) {}

 protected:
  Status evaluate(TickContext&) override { return Status::Success; }
};

void addKind(test::Fixture& f, const std::string& id, ParamSpec spec) {
  NodeManifest m{id, NodeCategory::Condition, "reads walk.max_speed", {}, {}, "test", 0, 0};
  m.params = {std::move(spec)};
  REQUIRE(f.registry.addSkill<ReadsSpeed>(m));
}

std::string tree(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}

}  // namespace

TEST_CASE("identical declarations of a parameter by two kinds are one parameter",
          "[load][params]") {
  test::Fixture f;
  addKind(f, "A", param("walk.max_speed", 0.3, 0.05, 0.5, "m/s", "as A says"));
  addKind(f, "B", param("walk.max_speed", 0.3, 0.05, 0.5, "m/s", "B words it otherwise"));
  REQUIRE(f.load(tree("<Sequence><A/><B/></Sequence>")));
  CHECK(f.params.size() == 1);
}

TEST_CASE("declarations that differ in default, range or unit are a load error naming both",
          "[load][params]") {
  const ParamSpec first = param("walk.max_speed", 0.3, 0.05, 0.5, "m/s", "");
  ParamSpec other = first;
  SECTION("default") { other.defaultValue = 0.35; }
  SECTION("range") { other.max = 2.0; }
  SECTION("unit") { other.unit = "km/h"; }
  SECTION("type") { other.type = ValueType::Int, other.defaultValue = 1; }
  test::Fixture f;
  addKind(f, "A", first);
  addKind(f, "B", other);
  CHECK_FALSE(f.load(tree("<Sequence><A/>\n<B/></Sequence>")));
  const std::string e = f.diag.str();
  CHECK_THAT(e, Catch::Contains("test.xml:2:") &&
                    Catch::Contains("B declares parameter 'walk.max_speed' as ") &&
                    Catch::Contains("already declared as double default 0.3 in [0.05, 0.5] m/s") &&
                    Catch::Contains("must agree in type, default, range and unit"));
}
