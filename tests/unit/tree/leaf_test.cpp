// AlwaysSuccess, AlwaysFailure and SetBlackboard (docs/trees.md; BT.CPP §4.1, §4.4).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("AlwaysSuccess and AlwaysFailure", "[tree][leaf]") {
  Fixture f;
  load(f, "<AlwaysSuccess/>");
  CHECK(f.tick() == Status::Success);
  Fixture g;
  load(g, "<AlwaysFailure/>");
  CHECK(g.tick() == Status::Failure);
}

TEST_CASE("SetBlackboard: a literal into an untyped entry takes the literal's own form",
          "[tree][setbb][difference]") {
  Fixture f;
  load(f,
       "<Sequence><SetBlackboard value=\"42\" output_key=\"{i}\"/><SetBlackboard value=\"0.5\" "
       "output_key=\"{d}\"/>"
       "<SetBlackboard value=\"ball\" output_key=\"{s}\"/></Sequence>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.blackboard->value(f.schema.find("i")) == Value(std::int64_t{42}));
  CHECK(f.blackboard->value(f.schema.find("d")) == Value(0.5));
  CHECK(f.blackboard->value(f.schema.find("s")) == Value(std::string("ball")));
}

TEST_CASE("SetBlackboard: a literal is converted to the type of a typed entry", "[tree][setbb]") {
  Fixture f;
  load(f,
       "<Sequence><SetBlackboard value=\"3\" output_key=\"{x}\"/><Copy in=\"{x}\" "
       "out=\"{y}\"/></Sequence>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.blackboard->value(f.schema.find("x")) == Value(3.0));
  CHECK(f.blackboard->value(f.schema.find("y")) == Value(4.0));
}

TEST_CASE("SetBlackboard: a literal that does not convert to the entry's type fails the node",
          "[tree][setbb][error]") {
  Fixture f;
  load(f,
       "<Sequence><SetBlackboard value=\"far\" output_key=\"{x}\"/><Copy in=\"{x}\"/></Sequence>");
  libero::test::ErrorLog log;
  f.ctx.trace = &log;
  CHECK(f.tick() == Status::Failure);
  CHECK_THAT(log.text, Catch::Contains("'far' is not a valid double for entry 'x'"));
  CHECK_FALSE(f.blackboard->has(f.schema.find("x")));
}

TEST_CASE("SetBlackboard: value=\"{src}\" copies the entry", "[tree][setbb]") {
  Fixture f;
  load(f,
       "<Sequence><Copy in=\"1\" out=\"{a}\"/><SetBlackboard value=\"{a}\" output_key=\"{b}\"/>"
       "<SetBlackboard value=\"{a}\" output_key=\"{untyped}\"/></Sequence>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.blackboard->value(f.schema.find("b")) == Value(2.0));
  CHECK(f.blackboard->value(f.schema.find("untyped")) == Value(2.0));
}

TEST_CASE("SetBlackboard: copying converts numbers exactly into a typed entry", "[tree][setbb]") {
  Fixture f;
  load(f,
       "<Sequence><SetBlackboard value=\"{n}\" output_key=\"{x}\"/><Copy in=\"{x}\"/></Sequence>");
  f.blackboard->set<std::int64_t>(f.schema.find("n"), 7);
  CHECK(f.tick() == Status::Success);
  CHECK(f.blackboard->value(f.schema.find("x")) == Value(7.0));
}

TEST_CASE("SetBlackboard: an unwritten source fails", "[tree][setbb]") {
  Fixture f;
  load(f, "<SetBlackboard value=\"{nothing}\" output_key=\"{b}\"/>");
  CHECK(f.tick() == Status::Failure);
}

TEST_CASE("SetBlackboard: output_key=\"k\" names the entry k, as BT.CPP writes it; so does {k}",
          "[tree][setbb][load][difference]") {
  Fixture f;
  load(f,
       "<Sequence><SetBlackboard value=\"2\" output_key=\"target\"/>"
       "<SetBlackboard value=\"{target}\" output_key=\"{copy}\"/></Sequence>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.blackboard->value(f.schema.find("target")) == Value(std::int64_t{2}));
  CHECK(f.blackboard->value(f.schema.find("copy")) == Value(std::int64_t{2}));
  // Text that is no key's shape (a brace missing) is still an error, not an odd entry.
  Fixture g;
  CHECK_FALSE(g.load(libero::test::bt("\n<SetBlackboard value=\"1\" output_key=\"{target\"/>")));
  CHECK_THAT(g.diag.str(),
             Catch::Contains("test.xml:2:") && Catch::Contains("needs a blackboard reference"));
}

TEST_CASE("SetBlackboard: writing a string again does not allocate once capacity is reached",
          "[tree][setbb]") {
  Fixture f;
  load(f,
       "<SetBlackboard value=\"a fairly long string beyond small-string size\" "
       "output_key=\"{s}\"/>");
  f.tick();
  const auto* first = f.blackboard->get<std::string>(f.schema.find("s"));
  REQUIRE(first);
  const char* data = first->data();
  f.tick();
  CHECK(f.blackboard->get<std::string>(f.schema.find("s"))->data() == data);
}
