#include "testing/coverage_keys.hpp"
#include "testing/inspect.hpp"

#include <algorithm>

namespace libero::testing {

namespace {
// Text order, except that runs of digits compare as numbers: "f.xml:9:11" before "f.xml:17:11".
bool naturalLess(const std::string& a, const std::string& b) {
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t ei = i, ej = j;
      while (ei < a.size() && digit(a[ei])) ++ei;
      while (ej < b.size() && digit(b[ej])) ++ej;
      while (i + 1 < ei && a[i] == '0') ++i;  // leading zeros do not count
      while (j + 1 < ej && b[j] == '0') ++j;
      if (ei - i != ej - j) return ei - i < ej - j;
      if (int c = a.compare(i, ei - i, b, j, ej - j)) return c < 0;
      i = ei, j = ej;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i, ++j;
  }
  return a.size() - i < b.size() - j;
}
}  // namespace

std::string nodeKey(const NodeInfo& node) {
  return node.where.str() + " node " + std::string(node.id());
}

Coverage coverageItems(const Program& program, const Behavior& instance) {
  Coverage c;
  for (const NodeInfo* n : program.nodes()) c.items.insert(nodeKey(*n));
  forEachNode(instance, [&](const Behavior& b, int) {
    for (auto& k : stateKeys(b)) c.items.insert(std::move(k));
    for (auto& k : optionKeys(b)) c.items.insert(std::move(k));
  });
  return c;
}

void Coverage::merge(const Coverage& other) {
  items.insert(other.items.begin(), other.items.end());
  reached.insert(other.reached.begin(), other.reached.end());
}

std::vector<std::string> Coverage::unreached() const {
  std::vector<std::string> out;
  for (const auto& i : items)
    if (!reached.count(i)) out.push_back(i);
  std::sort(out.begin(), out.end(), naturalLess);
  return out;
}

}  // namespace libero::testing
