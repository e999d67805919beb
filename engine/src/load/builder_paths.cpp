// Node paths: each node's stable path from the program's root, unique among its siblings
// (docs/reload.md, the matching rule).
#include "load/builder_impl.hpp"

#include <algorithm>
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

// A child's path: the parent's, '/', the name, and `#k` when k-1 earlier siblings share the name
// (ordinal 0: the name is unique). Written into room the caller sized with pathLength: a build
// writes one per node, and appending piece by piece to a string was a tenth of the build.
std::size_t digits(int ordinal) {
  std::size_t n = 1;
  for (; ordinal >= 10; ordinal /= 10) ++n;
  return n;
}
std::size_t pathLength(std::string_view parentPath, std::string_view name, int ordinal) {
  return (parentPath.empty() ? 0 : parentPath.size() + 1) + name.size() +
         (ordinal > 0 ? 1 + digits(ordinal) : 0);
}
char* writePath(char* out, std::string_view parentPath, std::string_view name, int ordinal) {
  if (!parentPath.empty()) {
    out = std::copy(parentPath.begin(), parentPath.end(), out);
    *out++ = '/';
  }
  out = std::copy(name.begin(), name.end(), out);
  if (ordinal > 0) {
    *out++ = '#';
    out = std::to_chars(out, out + digits(ordinal), ordinal).ptr;
  }
  return out;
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
  const int ordinal = same > 1 ? before + 1 : 0;
  std::string path(pathLength(parentPath, name, ordinal), '\0');
  writePath(path.data(), parentPath, name, ordinal);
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
  }
  for (auto& [k, ordinal] : of) {
    if (names[k].count == 1) ordinal = 0;  // unique among the siblings: no `#k`
    length += pathLength(parentPath, names[k].text, ordinal);
  }
  text_.resize(length);
  ends_.reserve(n);
  char* out = text_.data();
  for (const auto& [k, ordinal] : of) {
    out = writePath(out, parentPath, names[k].text, ordinal);
    ends_.push_back(static_cast<std::size_t>(out - text_.data()));
  }
}

}  // namespace libero
