// Tree nodes with pre-condition scripts (_skipIf, _while). They need the script compiler (the
// Lua work); until it is in the build they return early with a warning.
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("A leaf skipped by _skipIf is stepped over by Sequence", "[tree][skip][lua]") {
  LIBERO_REQUIRE_SCRIPTS();
  Fixture f;
  load(f, "<Sequence><Act name=\"A\" _skipIf=\"true\"/><Act name=\"B\"/></Sequence>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:B");
}

TEST_CASE("A Sequence of skipped leaves is SKIPPED and its Fallback parent moves on",
          "[tree][skip][lua]") {
  LIBERO_REQUIRE_SCRIPTS();
  Fixture f;
  load(f,
       "<Fallback><Sequence><Act name=\"A\" _skipIf=\"true\"/></Sequence><Act name=\"B\" "
       "_skipIf=\"true\"/>"
       "</Fallback>");
  CHECK(f.tick() == Status::Skipped);
  CHECK(f.journal.str().empty());
}

TEST_CASE("Parallel over children skipped by _skipIf", "[tree][skip][parallel][lua]") {
  LIBERO_REQUIRE_SCRIPTS();
  Fixture f;
  load(f, "<Parallel><Act name=\"A\" _skipIf=\"true\"/><Act name=\"B\"/></Parallel>");
  CHECK(f.tick() == Status::Success);
}
