#include "reload/adopt.hpp"

#include <string_view>
#include <unordered_map>
#include <vector>

namespace libero {

namespace {

void index(Behavior& b, std::unordered_map<std::string_view, Behavior*>& out) {
  out.emplace(b.info().path, &b);
  for (const auto& c : b.children()) index(*c, out);
}

// Adopts top-down so that a parent's state (an index into its children) is only kept when the
// parent itself is unchanged, and children are matched on their own.
std::size_t adopt(Behavior& fresh, const std::unordered_map<std::string_view, Behavior*>& old,
                  std::unordered_map<const Behavior*, bool>& taken) {
  std::size_t kept = 0;
  auto it = old.find(fresh.info().path);
  if (it != old.end()) {
    Behavior& prev = *it->second;
    if (prev.info().id == fresh.info().id && prev.info().fingerprint == fresh.info().fingerprint &&
        fresh.adoptState(prev)) {
      taken[&prev] = true;
      ++kept;
    }
  }
  for (const auto& c : fresh.children()) kept += adopt(*c, old, taken);
  return kept;
}

// Old nodes that were running and were not carried over must still be stopped: their halt
// logic (e.g. a skill's onHalted) runs. Deepest first, as BT.CPP halts.
void haltOrphans(Behavior& b, const std::unordered_map<const Behavior*, bool>& taken, TickContext& ctx) {
  for (const auto& c : b.children()) haltOrphans(*c, taken, ctx);
  if (b.status() == Status::Running && !taken.count(&b) && b.children().empty()) b.halt(ctx);
}

}  // namespace

std::size_t adoptUnchanged(Behavior& oldRoot, Behavior& newRoot, TickContext& ctx) {
  std::unordered_map<std::string_view, Behavior*> old;
  index(oldRoot, old);
  std::unordered_map<const Behavior*, bool> taken;
  std::size_t kept = adopt(newRoot, old, taken);
  haltOrphans(oldRoot, taken, ctx);
  return kept;
}

}  // namespace libero
