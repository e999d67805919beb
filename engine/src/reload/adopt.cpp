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
           std::unordered_map<std::string, Place>& out) {
  out.emplace(b.info().path(), Place{&b, parent, i});
  for (std::size_t k = 0; k < b.children().size(); ++k) index(*b.children()[k], &b, k, out);
}

bool same(const NodeInfo& a, const NodeInfo& b, const std::vector<std::string>& restart) {
  if (a.fingerprint != b.fingerprint || a.id != b.id) return false;
  for (const auto& k : restart)
    if (k == a.id) return false;
  return true;
}

struct Move {
  Behavior* freshParent;
  std::size_t freshIndex;
  Place old;
};

// Top-down, so that a parent's state (an index into its children) is only kept when the parent
// itself is unchanged; children are matched on their own.
std::size_t adopt(Behavior& fresh, Behavior* parent, std::size_t i,
                  const std::unordered_map<std::string, Place>& old,
                  std::unordered_set<const Behavior*>& taken, std::vector<Move>& moves,
                  const std::vector<std::string>& restart) {
  std::size_t kept = 0;
  auto it = old.find(fresh.info().path());
  if (it != old.end() && same(it->second.node->info(), fresh.info(), restart)) {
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
    kept += adopt(*fresh.children()[k], &fresh, k, old, taken, moves, restart);
  return kept;
}

// Old nodes that were running and were not carried over must still be stopped: their halt
// logic (a skill's onHalted) runs. Leaves only, deepest first, as BT.CPP halts.
void haltOrphans(Behavior& b, const std::unordered_set<const Behavior*>& taken, TickContext& ctx) {
  for (const auto& c : b.children()) haltOrphans(*c, taken, ctx);
  if (b.status() == Status::Running && !taken.count(&b) && b.children().empty()) b.halt(ctx);
}

}  // namespace

std::vector<std::int32_t> planAdoption(const Program& old, const Program& fresh,
                                       const std::vector<std::string>& restartKinds) {
  std::unordered_map<std::string, std::int32_t> byPath;
  for (std::size_t k = 0; k < old.nodes().size();
       ++k)  // the index is the node's pre-order position
    byPath.emplace(old.nodes()[k]->path(), static_cast<std::int32_t>(k));
  std::vector<std::int32_t> plan(fresh.nodes().size(), -1);
  for (std::size_t j = 0; j < plan.size(); ++j) {
    const NodeInfo& n = *fresh.nodes()[j];
    auto it = byPath.find(n.path());
    if (it != byPath.end() &&
        same(*old.nodes()[static_cast<std::size_t>(it->second)], n, restartKinds))
      plan[j] = it->second;
  }
  return plan;
}

AdoptResult adoptUnchanged(Behavior& oldRoot, Behavior& newRoot, TickContext& ctx,
                           const std::vector<std::string>& restartKinds) {
  std::unordered_map<std::string, Place> old;
  index(oldRoot, nullptr, 0, old);
  std::unordered_set<const Behavior*> taken;
  std::vector<Move> moves;
  AdoptResult r;
  r.kept = adopt(newRoot, nullptr, 0, old, taken, moves, restartKinds);
  haltOrphans(oldRoot, taken, ctx);
  // The old leaf goes into the new instance, the fresh one it replaces into the old instance
  // (which the caller destroys).
  for (const Move& m : moves) m.freshParent->swapChild(m.freshIndex, *m.old.parent, m.old.index);
  r.moved = moves.size();
  return r;
}

}  // namespace libero
