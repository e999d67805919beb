#include "reload/adopt.hpp"

#include <unordered_set>
#include <utility>
#include <vector>

namespace libero {

namespace {

// Whether two nodes end their paths alike: the same segment and ordinal, both below a parent or
// both not. Below parents at one path, they are then at one path themselves (NodeInfo::path):
// matching walks down from the roots instead of making and hashing every node's path.
bool sameLastStep(const NodeInfo& a, const NodeInfo& b) {
  return a.segment() == b.segment() && a.ordinal == b.ordinal && !a.parent == !b.parent;
}

struct Place {
  Behavior* node = nullptr;    // null: no old node at this path
  Behavior* parent = nullptr;  // null for the root
  std::size_t index = 0;
};

bool same(const NodeInfo& a, const NodeInfo& b, const std::vector<std::string>& restart) {
  if (a.fingerprint != b.fingerprint || a.id() != b.id()) return false;
  for (const auto& k : restart)
    if (k == a.id()) return false;
  return true;
}

struct Move {
  Behavior* freshParent;
  std::size_t freshIndex;
  Place old;
};

// Top-down, so that a parent's state (an index into its children) is only kept when the parent
// itself is unchanged; children are matched on their own. `old` is the old node at fresh's path.
std::size_t adopt(Behavior& fresh, Behavior* parent, std::size_t i, const Place& old,
                  std::unordered_set<const Behavior*>& taken, std::vector<Move>& moves,
                  const std::vector<std::string>& restart) {
  std::size_t kept = 0;
  if (old.node && same(old.node->info(), fresh.info(), restart)) {
    Behavior& prev = *old.node;
    const bool leaf = fresh.children().empty() && prev.children().empty();
    if (leaf && parent && old.parent) {
      moves.push_back({parent, i, old});
      taken.insert(&prev);
      ++kept;
    } else if (fresh.adoptState(prev)) {
      taken.insert(&prev);
      ++kept;
    }
  }
  for (std::size_t k = 0; k < fresh.children().size(); ++k) {
    Behavior& child = *fresh.children()[k];
    Place at;
    if (old.node) {
      const auto olds = old.node->children();
      for (std::size_t m = 0; m < olds.size() && !at.node; ++m)
        if (sameLastStep(olds[m]->info(), child.info())) at = {olds[m].get(), old.node, m};
    }
    kept += adopt(child, &fresh, k, at, taken, moves, restart);
  }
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
  const auto& olds = old.nodes();
  const auto& news = fresh.nodes();
  // Each old node's children, in order, as lists threaded through two arrays (indices are
  // pre-order positions); the nodes without a parent (the root) apart.
  std::vector<std::int32_t> firstChild(olds.size(), -1), nextSibling(olds.size(), -1), tops;
  for (std::size_t k = olds.size(); k-- > 0;) {
    const auto self = static_cast<std::int32_t>(k);
    if (const NodeInfo* p = olds[k]->parent) {
      nextSibling[k] = std::exchange(firstChild[p->index], self);
    } else {
      tops.insert(tops.begin(), self);
    }
  }
  // at[j]: the old node at the path of the new node j, found below the one at its parent's
  // (a parent comes before its children in pre-order).
  std::vector<std::int32_t> at(news.size(), -1), plan(news.size(), -1);
  for (std::size_t j = 0; j < news.size(); ++j) {
    const NodeInfo& n = *news[j];
    std::int32_t found = -1;
    if (!n.parent) {
      for (std::int32_t k : tops)
        if (sameLastStep(*olds[static_cast<std::size_t>(k)], n)) {
          found = k;
          break;
        }
    } else if (const std::int32_t above = at[n.parent->index]; above >= 0) {
      for (std::int32_t c = firstChild[static_cast<std::size_t>(above)]; c >= 0;
           c = nextSibling[static_cast<std::size_t>(c)])
        if (sameLastStep(*olds[static_cast<std::size_t>(c)], n)) {
          found = c;
          break;
        }
    }
    at[j] = found;
    if (found >= 0 && same(*olds[static_cast<std::size_t>(found)], n, restartKinds))
      plan[j] = found;
  }
  return plan;
}

AdoptResult adoptUnchanged(Behavior& oldRoot, Behavior& newRoot, TickContext& ctx,
                           const std::vector<std::string>& restartKinds) {
  const Place rootAt =
      sameLastStep(oldRoot.info(), newRoot.info()) ? Place{&oldRoot, nullptr, 0} : Place{};
  std::unordered_set<const Behavior*> taken;
  std::vector<Move> moves;
  AdoptResult r;
  r.kept = adopt(newRoot, nullptr, 0, rootAt, taken, moves, restartKinds);
  haltOrphans(oldRoot, taken, ctx);
  // The old leaf goes into the new instance, the fresh one it replaces into the old instance
  // (which the caller destroys).
  for (const Move& m : moves) m.freshParent->swapChild(m.freshIndex, *m.old.parent, m.old.index);
  r.moved = moves.size();
  return r;
}

}  // namespace libero
