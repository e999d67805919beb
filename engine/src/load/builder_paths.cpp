// Node paths: each node's stable path from the program's root, unique among its siblings
// (docs/reload.md, the matching rule).
#include "load/builder_impl.hpp"

#include <charconv>

namespace libero {

using namespace std::string_view_literals;

// The instance name of a child element as a view into the definition (no allocation: this runs
// for every sibling of every node).
namespace {

std::string_view instanceName(const NodeDef& d) {
  if (const AttributeDef* n = d.attribute("name")) return n->value;
  const std::string_view tag = d.tag;
  if (tag == "SubTree"sv || tag == "Action"sv || tag == "Condition"sv || tag == "Control"sv ||
      tag == "Decorator"sv) {
    if (const AttributeDef* id = d.attribute("ID")) return id->value;
  }
  return tag;
}

// Appends `name`, or `name#k` when k-1 earlier siblings share the name, to the parent's path.
void appendPath(std::string& out, std::string_view parentPath, std::string_view name, int ordinal) {
  if (!parentPath.empty()) out.append(parentPath).push_back('/');
  out.append(name);
  if (ordinal > 0) {
    char digits[16];
    const auto end = std::to_chars(digits, digits + sizeof digits, ordinal).ptr;
    out.push_back('#');
    out.append(digits, end);
  }
}

}  // namespace

std::string Builder::childPath(std::string_view parentPath, const std::vector<NodeDef>& siblings,
                               std::size_t i) const {
  const std::string_view name = instanceName(siblings[i]);
  int same = 0, before = 0;
  for (std::size_t j = 0; j < siblings.size(); ++j) {
    if (instanceName(siblings[j]) == name) {
      ++same;
      if (j < i) ++before;
    }
  }
  std::string path;
  appendPath(path, parentPath, name, same > 1 ? before + 1 : 0);
  return path;
}

// One pass over the siblings: each is compared with the distinct names seen so far (childPath(i)
// for every i is quadratic in the siblings).
ChildPaths::ChildPaths(std::string_view parentPath, const std::vector<NodeDef>& siblings) {
  const std::size_t n = siblings.size();
  if (n == 0) return;
  struct Name {
    std::string_view text;
    int count = 0;  // siblings with this name
  };
  std::vector<Name> names;
  std::vector<std::pair<std::size_t, int>> of(n);  // sibling -> its name, its ordinal
  std::size_t length = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view name = instanceName(siblings[i]);
    std::size_t k = 0;
    while (k < names.size() && names[k].text != name) ++k;
    if (k == names.size()) names.push_back({name, 0});
    of[i] = {k, ++names[k].count};
    length += parentPath.size() + 1 + name.size() + 8;  // room for '#' and the ordinal
  }
  text_.reserve(length);
  ends_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Name& name = names[of[i].first];
    appendPath(text_, parentPath, name.text, name.count > 1 ? of[i].second : 0);
    ends_.push_back(text_.size());
  }
}

}  // namespace libero
