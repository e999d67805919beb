#include <algorithm>
// The Groot2 TreeNodesModel export (reference/bt-semantics.md §8.3), parsed back with pugixml.
#include <catch2/catch.hpp>
#include <libero/plugin_loader.hpp>

#include <pugixml.hpp>

using namespace libero;

namespace {

struct Model {
  Registry registry;
  pugi::xml_document doc;
  std::string text;
  explicit Model(bool builtins) {
    registerBuiltinNodes(registry);
    Diagnostics diag;
    PluginLoader loader;
    REQUIRE(
        loader.load(std::string(LIBERO_TEST_PLUGIN_DIR) + "/libero_counter.so", registry, diag));
    text = writeGrootModel(registry, builtins);
    REQUIRE(doc.load_string(text.c_str()));
  }
  pugi::xml_node model() const { return doc.child("root").child("TreeNodesModel"); }
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (auto n : model().children()) out.push_back(n.attribute("ID").value());
    return out;
  }
  pugi::xml_node entry(const char* id) const { return model().find_child_by_attribute("ID", id); }
};

}  // namespace

TEST_CASE("Groot model: a BTCPP_format 4 root with one TreeNodesModel", "[plugin][groot]") {
  Model m(false);
  CHECK(std::string(m.doc.child("root").attribute("BTCPP_format").value()) == "4");
  CHECK(m.model());
  CHECK(m.text.rfind("<?xml", 0) == std::string::npos);
  CHECK_THAT(m.text, Catch::Contains("\n    <TreeNodesModel>"));  // 4-space indentation
}

TEST_CASE("Groot model: entries sorted by ID, built-in nodes only on request", "[plugin][groot]") {
  CHECK(Model(false).ids() == std::vector<std::string>{"TestAt", "TestCounter"});
  Model all(true);
  const auto ids = all.ids();
  CHECK(std::is_sorted(ids.begin(), ids.end()));
  CHECK(std::count(ids.begin(), ids.end(), "Sequence") == 1);
  CHECK(std::count(ids.begin(), ids.end(), "TestAt") == 1);
  CHECK(ids.size() > 3);
  CHECK(std::string(all.entry("Sequence").name()) == "Control");
}

TEST_CASE("Groot model: element per category, ports with type, default and description",
          "[plugin][groot]") {
  Model m(false);
  pugi::xml_node counter = m.entry("TestCounter");
  CHECK(std::string(counter.name()) == "Action");
  pugi::xml_node target = counter.find_child_by_attribute("input_port", "name", "target");
  REQUIRE(target);
  CHECK(std::string(target.attribute("type").value()) == "int");
  CHECK(std::string(target.attribute("default").value()) == "3");
  CHECK(std::string(target.text().get()) == "ticks until success");
  pugi::xml_node count = counter.find_child_by_attribute("output_port", "name", "count");
  REQUIRE(count);
  CHECK(std::string(count.attribute("default").value()) == "{count}");

  pugi::xml_node at = m.entry("TestAt");
  CHECK(std::string(at.name()) == "Condition");
  pugi::xml_node where = at.find_child_by_attribute("input_port", "name", "where");
  CHECK(std::string(where.attribute("type").value()) == "libero::Pose2");
  CHECK_FALSE(where.attribute("default"));  // required port: no default attribute
  CHECK(std::string(
            at.find_child_by_attribute("input_port", "name", "goal").attribute("type").value()) ==
        "libero::Vec2");
  CHECK(std::string(at.find_child_by_attribute("input_port", "name", "tolerance")
                        .attribute("type")
                        .value()) == "double");
}

TEST_CASE("Groot model: description and plugin as metadata fields", "[plugin][groot]") {
  Model m(false);
  pugi::xml_node fields = m.entry("TestCounter").child("MetadataFields");
  REQUIRE(fields);
  CHECK(std::string(fields.find_child_by_attribute("Metadata", "plugin", "counter").name()) ==
        "Metadata");
  CHECK(std::string(fields.first_child().attribute("description").value()) ==
        "Counts its ticks; succeeds at the target");
}

TEST_CASE("Groot model: type names of every value type", "[plugin][groot]") {
  CHECK(grootTypeName(ValueType::Bool) == "bool");
  CHECK(grootTypeName(ValueType::Int) == "int");
  CHECK(grootTypeName(ValueType::Double) == "double");
  CHECK(grootTypeName(ValueType::String) == "std::string");
  CHECK(grootTypeName(ValueType::Vec2) == "libero::Vec2");
  CHECK(grootTypeName(ValueType::Pose2) == "libero::Pose2");
  CHECK(grootTypeName(ValueType::Any) == "BT::AnyTypeAllowed");
}
