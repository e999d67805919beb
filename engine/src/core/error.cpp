#include <libero/error.hpp>

#include <algorithm>
#include <mutex>
#include <ostream>
#include <unordered_set>

namespace libero {

const std::string FileName::empty_;

std::ostream& operator<<(std::ostream& out, const FileName& f) { return out << f.str(); }

namespace {
struct NameHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
}  // namespace

FileName::FileName(std::string_view name) {
  if (name.empty()) return;
  // Readers run on the reload worker and on the loop thread at once. A node-based set keeps
  // every interned string where it is as the table grows.
  static std::mutex mutex;
  static std::unordered_set<std::string, NameHash, std::equal_to<>> table;
  std::lock_guard lock(mutex);
  auto it = table.find(name);
  if (it == table.end()) it = table.emplace(name).first;
  name_ = &*it;
}

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file.str();
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

std::string Diagnostic::str() const {
  std::string s = where.str() + ": error: " + message;
  if (!hint.empty()) s += " (" + hint + ")";
  return s;
}

void Diagnostics::error(SourceLocation where, std::string message, std::string hint) {
  items_.push_back({std::move(where), std::move(message), std::move(hint)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

void Diagnostics::appendOnce(const Diagnostics& other) {
  std::unordered_set<std::string> seen;
  for (const auto& d : items_) seen.insert(d.str());
  for (const auto& d : other.items_)
    if (seen.insert(d.str()).second) items_.push_back(d);
}

std::string Diagnostics::str() const {
  std::string s;
  for (const auto& d : items_) s += d.str() + "\n";
  return s;
}

LoadError::LoadError(Diagnostics d)
    : std::runtime_error(d.empty() ? std::string("load failed") : d.str()),
      diagnostics_(std::move(d)) {}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                  std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string closestMatch(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const auto& c : candidates) {
    std::size_t d = editDistance(name, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best = closestMatch(name, candidates);
  return best.empty() ? std::string() : "did you mean '" + best + "'?";
}

}  // namespace libero
