#include "reload/adopt.hpp"

#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace libero {

namespace {

struct Place {
  Behavior* node;
  Behavior* parent;  // null for the root
  std::size_t index;
};

void index(Behavior& b, Behavior* parent, std::size_t i,
           std::unordered_map<std::string_view, Place>& out) {
  out.emplace(b.info().path, Place{&b, parent, i});
  for (std::size_t k = 0; k < b.children().size(); ++k) index(*b.children()[k], &b, k, out);
}

bool same(const Behavior& a, const Behavior& b) {
  return a.info().id == b.info().id && a.info().fingerprint == b.info().fingerprint;
}

struct Move {
  Behavior* freshParent;
  std::size_t freshIndex;
  Place old;
};

// Top-down, so that a parent's state (an index into its children) is only kept when the parent
// itself is unchanged; children are matched on their own.
std::size_t adopt(Behavior& fresh, Behavior* parent, std::size_t i,
                  const std::unordered_map<std::string_view, Place>& old,
                  std::unordered_set<const Behavior*>& taken, std::vector<Move>& moves) {
  std::size_t kept = 0;
  auto it = old.find(fresh.info().path);
  if (it != old.end() && same(*it->second.node, fresh)) {
    Behavior& prev = *it->second.node;
    const bool leaf = fresh.children().empty() && prev.children().empty();
    if (leaf && parent && it->second.parent) {
      moves.push_back({parent, i, it->second});
      taken.insert(&prev);
      ++kept;
    } else if (fresh.adoptState(prev)) {
      taken.insert(&prev);
      ++kept;
    }
  }
  for (std::size_t k = 0; k < fresh.children().size(); ++k)
    kept += adopt(*fresh.children()[k], &fresh, k, old, taken, moves);
  return kept;
}

// Old nodes that were running and were not carried over must still be stopped: their halt
// logic (a skill's onHalted) runs. Leaves only, deepest first, as BT.CPP halts.
void haltOrphans(Behavior& b, const std::unordered_set<const Behavior*>& taken, TickContext& ctx) {
  for (const auto& c : b.children()) haltOrphans(*c, taken, ctx);
  if (b.status() == Status::Running && !taken.count(&b) && b.children().empty()) b.halt(ctx);
}

}  // namespace

AdoptResult adoptUnchanged(Behavior& oldRoot, Behavior& newRoot, TickContext& ctx) {
  std::unordered_map<std::string_view, Place> old;
  index(oldRoot, nullptr, 0, old);
  std::unordered_set<const Behavior*> taken;
  std::vector<Move> moves;
  AdoptResult r;
  r.kept = adopt(newRoot, nullptr, 0, old, taken, moves);
  haltOrphans(oldRoot, taken, ctx);
  // The old leaf goes into the new instance, the fresh one it replaces into the old instance
  // (which the caller destroys).
  for (const Move& m : moves) m.freshParent->swapChild(m.freshIndex, *m.old.parent, m.old.index);
  r.moved = moves.size();
  return r;
}

}  // namespace libero
