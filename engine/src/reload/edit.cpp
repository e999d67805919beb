#include "reload/edit.hpp"

#include "reload/adopt.hpp"

#include <algorithm>
#include <span>

namespace libero {

namespace {

// An instance flattened in pre-order: where each node is and how big its subtree is.
struct ShapeNode {
  std::int32_t parent;  // -1 for the root
  std::uint32_t index;  // among the parent's children
  std::uint32_t size;   // nodes in its subtree, itself included
  std::uint32_t children;
  Behavior* object;
};

void flatten(Behavior& b, std::int32_t parent, std::uint32_t index, std::vector<ShapeNode>& out) {
  const std::size_t at = out.size();
  out.push_back({parent, index, 1, static_cast<std::uint32_t>(b.children().size()), &b});
  for (std::size_t k = 0; k < b.children().size(); ++k)
    flatten(*b.children()[k], static_cast<std::int32_t>(at), static_cast<std::uint32_t>(k), out);
  out[at].size = static_cast<std::uint32_t>(out.size() - at);
}

// The shape of `program`'s instances, from one made here; empty when its pre-order is not the
// program's node table (then nothing can be planned by index).
std::vector<ShapeNode> shapeOf(const Behavior& instance, const Program& program) {
  std::vector<ShapeNode> shape;
  shape.reserve(program.nodes().size());
  flatten(const_cast<Behavior&>(instance), -1, 0, shape);
  if (shape.size() != program.nodes().size()) return {};
  for (std::size_t i = 0; i < shape.size(); ++i)
    if (&shape[i].object->info() != program.nodes()[i]) return {};
  return shape;
}

// The top-down walk of the new program that decides, node by node, which old object stands for
// it (docs/reload.md, "The swap").
class Planner {
 public:
  Planner(const std::vector<ShapeNode>& olds, const std::vector<ShapeNode>& news, const Program& to,
          std::vector<std::int32_t> predecessor, EditPlan& plan)
      : o_(olds),
        n_(news),
        to_(to),
        pred_(std::move(predecessor)),
        plan_(plan),
        taken_(olds.size(), 0) {}

  void run() {
    plan_.source.assign(n_.size(), -1);
    if (keepable(0)) {
      inPlace(0, 0);
    } else {
      plan_.replaces.push_back({ref(0), 0});
      fresh(0, false);
    }
    for (std::uint32_t i = 0; i < o_.size(); ++i)
      if (o_[i].children == 0 && !taken_[i]) plan_.orphans.push_back(ref(i));
  }

  // A graft takes an old object out of its old parent, which must not stay in the instance
  // itself. Paths are unique, so it never does; checked because a hole in a live node would be
  // fatal.
  bool valid() const {
    for (const auto& g : plan_.grafts) {
      const std::int32_t parent = o_[g.old.node].parent;
      if (parent < 0 || taken_[static_cast<std::size_t>(parent)] == kInPlace) return false;
    }
    return true;
  }

 private:
  EditPlan::OldRef ref(std::uint32_t i) {
    EditPlan::OldRef r{i, static_cast<std::uint32_t>(plan_.steps.size()), 0};
    for (std::int32_t at = static_cast<std::int32_t>(i); o_[at].parent >= 0; at = o_[at].parent) {
      plan_.steps.push_back(o_[at].index);
      ++r.length;
    }
    std::reverse(plan_.steps.begin() + r.begin, plan_.steps.end());
    return r;
  }

  // Every child of new node j that has a predecessor has it at the same place under old node i.
  bool aligned(std::uint32_t j, std::uint32_t i) const {
    if (n_[j].children != o_[i].children) return false;
    for (std::uint32_t k = 0, cj = j + 1, ci = i + 1; k < n_[j].children;
         ++k, cj += n_[cj].size, ci += o_[ci].size)
      if (pred_[cj] >= 0 && pred_[cj] != static_cast<std::int32_t>(ci)) return false;
    return true;
  }

  // The old object of j's predecessor may stand for j: a leaf (the rule moves leaves; not the
  // root, which has no parent), or an inner node whose object is made from its element alone
  // and whose children line up (each one then is decided on its own).
  bool keepable(std::uint32_t j) const {
    const std::int32_t p = pred_[j];
    if (p < 0) return false;
    const auto i = static_cast<std::uint32_t>(p);
    const bool leafs = n_[j].children == 0 && o_[i].children == 0;
    if (leafs) return j != 0;
    if (n_[j].children == 0 || o_[i].children == 0) return false;
    return n_[j].object->reusableOnReload() && aligned(j, i);
  }

  // Old node i stays as new node j; its children that cannot stay are replaced.
  void inPlace(std::uint32_t j, std::uint32_t i) {
    taken_[i] = kInPlace;
    plan_.source[j] = static_cast<std::int32_t>(i);
    ++plan_.kept;
    for (std::uint32_t k = 0, cj = j + 1, ci = i + 1; k < n_[j].children;
         ++k, cj += n_[cj].size, ci += o_[ci].size) {
      if (pred_[cj] == static_cast<std::int32_t>(ci) && keepable(cj)) {
        inPlace(cj, ci);
      } else {
        plan_.replaces.push_back({ref(ci), cj});
        fresh(cj, false);
      }
    }
  }

  // New node j is a fresh object. Under a reference to a definition whose call site changed
  // (`scope`), ports may bind other entries: inner nodes are fresh there (they adopt state, as
  // the matching rule says); leaves still move.
  void fresh(std::uint32_t j, bool scope) {
    const std::int32_t p = pred_[j];
    if (p >= 0) plan_.adopts.push_back({j, ref(static_cast<std::uint32_t>(p))});
    if (p >= 0) taken_[static_cast<std::size_t>(p)] = kAdopted;  // halted at the swap if it fails
    scope = scope || (p < 0 && to_.defines(std::string(n_[j].object->info().id())));
    for (std::uint32_t k = 0, cj = j + 1; k < n_[j].children; ++k, cj += n_[cj].size) {
      const std::int32_t q = pred_[cj];
      const bool leaf =
          q >= 0 && n_[cj].children == 0 && o_[static_cast<std::size_t>(q)].children == 0;
      if (leaf || (!scope && keepable(cj))) {
        plan_.grafts.push_back({j, k, ref(static_cast<std::uint32_t>(q))});
        inPlace(cj, static_cast<std::uint32_t>(q));
      } else {
        fresh(cj, scope);
      }
    }
  }

  const std::vector<ShapeNode>& o_;
  const std::vector<ShapeNode>& n_;
  const Program& to_;
  std::vector<std::int32_t> pred_;
  EditPlan& plan_;
  static constexpr char kInPlace = 1, kAdopted = 2;
  std::vector<char> taken_;  // per old node: 0, or what became of it
};

// The old node a reference names, when it is there (and its parent into `parent`); null
// otherwise.
Behavior* resolve(Behavior& root, const EditPlan& plan, const EditPlan::OldRef& r,
                  const Program& from, Behavior** parent = nullptr) {
  Behavior* at = &root;
  Behavior* above = nullptr;
  for (std::uint32_t s = 0; s < r.length; ++s) {
    const std::uint32_t k = plan.steps[r.begin + s];
    if (k >= at->children().size() || !at->children()[k]) return nullptr;
    above = at;
    at = at->children()[k].get();
  }
  // The agent checked that its instance is the one the plan was made for (same program, same
  // lineage); this is only a guard against a broken plan, so it is cheap: no path comparison.
  if (at->info().fingerprint != from.nodes()[r.node]->fingerprint) return nullptr;
  if (parent) *parent = above;
  return at;
}

}  // namespace

std::shared_ptr<const EditPlan> planEdit(const Program& from, const Program& to,
                                         const std::vector<std::string>& restartKinds) {
  // Instances made here only for their shape: never ticked, destroyed on this thread.
  const std::unique_ptr<Behavior> oldInstance = from.instantiate(), newInstance = to.instantiate();
  if (!oldInstance || !newInstance) return nullptr;
  const std::vector<ShapeNode> olds = shapeOf(*oldInstance, from), news = shapeOf(*newInstance, to);
  if (olds.empty() || news.empty()) return nullptr;
  auto plan = std::make_shared<EditPlan>();
  plan->oldNodes = olds.size();
  plan->newNodes = news.size();
  plan->to = &to;
  Planner planner(olds, news, to, planAdoption(from, to, restartKinds), *plan);
  planner.run();
  const std::size_t grafts = plan->grafts.size();
  auto address = [&](std::uint32_t op) {
    const EditPlan::OldRef& r = op < grafts ? plan->grafts[op].old : plan->replaces[op - grafts].at;
    return std::span<const std::uint32_t>(plan->steps).subspan(r.begin, r.length);
  };
  plan->order.resize(grafts + plan->replaces.size());
  for (std::uint32_t k = 0; k < plan->order.size(); ++k) plan->order[k] = k;
  std::sort(plan->order.begin(), plan->order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto x = address(a), y = address(b);
    return std::lexicographical_compare(y.begin(), y.end(), x.begin(), x.end());
  });
  return planner.valid() ? plan : nullptr;
}

std::shared_ptr<InstanceEdit> prepareEdit(std::shared_ptr<const EditPlan> plan, const Program& to) {
  if (!plan || to.nodes().size() != plan->newNodes) return nullptr;
  // Only the fresh subtrees the plan puts in are made, not the whole program: the planner makes
  // a node fresh only under a replaced one, so every graft's parent and every adopter is a node
  // of one of them, found by its pre-order index from the subtree's root.
  auto edit = std::make_shared<InstanceEdit>();
  edit->graftParents.assign(plan->grafts.size(), nullptr);
  edit->adopters.assign(plan->adopts.size(), nullptr);
  std::vector<ShapeNode> shape;
  for (const auto& r : plan->replaces) {
    std::unique_ptr<Behavior> subtree = to.instantiate(*to.nodes()[r.fresh]);
    if (!subtree) return nullptr;
    shape.clear();
    flatten(*subtree, -1, 0, shape);
    const std::size_t begin = r.fresh, end = begin + shape.size();
    if (end > to.nodes().size()) return nullptr;
    for (std::size_t k = 0; k < shape.size(); ++k)
      if (&shape[k].object->info() != to.nodes()[begin + k]) return nullptr;
    auto in = [&](std::uint32_t j, Behavior*& out) {
      if (j >= begin && j < end) out = shape[j - begin].object;
    };
    for (std::size_t k = 0; k < plan->grafts.size(); ++k)
      in(plan->grafts[k].parent, edit->graftParents[k]);
    for (std::size_t k = 0; k < plan->adopts.size(); ++k)
      in(plan->adopts[k].fresh, edit->adopters[k]);
    edit->subtrees.push_back(std::move(subtree));
  }
  for (const Behavior* b : edit->graftParents)
    if (!b) return nullptr;
  for (const Behavior* b : edit->adopters)
    if (!b) return nullptr;
  edit->unused.reserve(plan->grafts.size());
  edit->plan = std::move(plan);
  return edit;
}

void warmPlan(const EditPlan& plan, const Program& from, WarmList& out) {
  out.object(&plan);
  out.items(plan.steps);
  out.items(plan.replaces);
  out.items(plan.grafts);
  out.items(plan.adopts);
  out.items(plan.orphans);
  out.items(plan.order);
  out.object(&from);  // its node table's bounds
  // Each old node named is checked against the fingerprint `from` has for it.
  auto node = [&](const EditPlan::OldRef& r) {
    const NodeInfo* const& info = from.nodes()[r.node];
    out.object(&info);
    out.object(&info->fingerprint);
  };
  for (const auto& r : plan.replaces) node(r.at);
  for (const auto& g : plan.grafts) node(g.old);
  for (const auto& a : plan.adopts) node(a.old);
  for (const auto& r : plan.orphans) node(r);
  // What the fresh subtrees' first ticks read of the new program (port bindings and literals,
  // a state machine's tables): the same for every robot of the role, so listed once, here.
  for (const auto& r : plan.replaces)
    plan.to->tickMemory(*plan.to->nodes()[r.fresh],
                        [&](const void* p, std::size_t bytes) { out.add(p, bytes); });
}

void warmEdit(const InstanceEdit& edit, WarmList& out) {
  // A fresh node: its object, from the start of the most derived one. Its size is not known
  // here: three lines hold the Behavior base and the ports and state of most node kinds; a bigger
  // object's further lines come when it ticks. A prefetch past an object's end costs a line of
  // cache, never a fault.
  constexpr std::size_t kObjectBytes = 3 * WarmList::kLine;
  auto fresh = [&](const Behavior* b) { out.add(dynamic_cast<const void*>(b), kObjectBytes); };
  out.object(&edit);
  out.items(edit.subtrees);
  out.items(edit.graftParents);
  out.items(edit.adopters);
  out.add(edit.unused.data(), edit.unused.capacity() * sizeof(edit.unused[0]));
  // Last, as it may fill the list: each fresh subtree whole, as its first tick reads it: every
  // node's object, its children's pointers and its pre/post-conditions (what it reads of the
  // program: warmPlan). The worker wrote all of them, so the loop thread's first tick found each in
  // the other core's cache, one after the other (docs/reload.md, "Where they stand").
  for (const auto& s : edit.subtrees)
    forEachNode(*s, [&](const Behavior& b, int) {
      fresh(&b);
      out.add(b.children().data(), b.children().size_bytes());
      out.object(b.hooks());
    });
}

std::shared_ptr<const ProgramLineage> editedLineage(const EditPlan& plan,
                                                    const std::shared_ptr<const Program>& from,
                                                    const ProgramLineage& old) {
  auto next = std::make_shared<ProgramLineage>();
  // remap[o]: the new origin of an old node of origin o (0: not seen yet).
  std::vector<std::uint32_t> remap(old.older.size() + 1, 0);
  bool any = false;
  next->origin.assign(plan.source.size(), 0);
  for (std::size_t j = 0; j < plan.source.size(); ++j) {
    const std::int32_t s = plan.source[j];
    if (s < 0) continue;
    const std::uint32_t o = old.origin.empty() ? 0 : old.origin[static_cast<std::size_t>(s)];
    if (remap[o] == 0) {
      next->older.push_back(o == 0 ? from : old.older[o - 1]);
      remap[o] = static_cast<std::uint32_t>(next->older.size());
    }
    next->origin[j] = remap[o];
    any = true;
  }
  if (!any) next->origin.clear();
  return next;
}

std::optional<std::size_t> applyEdit(std::unique_ptr<Behavior>& root, InstanceEdit& e,
                                     const Program& from, TickContext& ctx) {
  const EditPlan& plan = *e.plan;
  if (!root || e.subtrees.size() != plan.replaces.size() || from.nodes().size() != plan.oldNodes)
    return std::nullopt;
  // Every old node named is found before anything changes: all or nothing. The walks are over
  // the running instance, which the loop thread has in its cache: they are made again below
  // rather than stored.
  auto found = [&](const EditPlan::OldRef& r) { return resolve(*root, plan, r, from) != nullptr; };
  for (const auto& r : plan.replaces)
    if (!found(r.at)) return std::nullopt;
  for (const auto& g : plan.grafts)
    if (!g.old.length || !found(g.old)) return std::nullopt;
  for (const auto& a : plan.adopts)
    if (!found(a.old)) return std::nullopt;
  for (const auto& r : plan.orphans)
    if (!found(r)) return std::nullopt;

  std::size_t kept = plan.kept;
  for (std::size_t k = 0; k < plan.adopts.size(); ++k) {
    Behavior& prev = *resolve(*root, plan, plan.adopts[k].old, from);
    if (e.adopters[k]->adoptState(prev))
      ++kept;
    else if (prev.children().empty() && prev.status() == Status::Running)
      prev.halt(ctx);
  }
  // As the matching rule: running leaves that found no successor, in pre-order.
  for (const auto& r : plan.orphans) {
    Behavior& b = *resolve(*root, plan, r, from);
    if (b.status() == Status::Running) b.halt(ctx);
  }
  for (std::uint32_t op : plan.order) {
    const bool graft = op < plan.grafts.size();
    const EditPlan::OldRef& r =
        graft ? plan.grafts[op].old : plan.replaces[op - plan.grafts.size()].at;
    Behavior* parent = nullptr;
    resolve(*root, plan, r, from, &parent);
    const std::uint32_t index = r.length ? plan.steps[r.begin + r.length - 1] : 0;
    if (graft) {  // the old node goes into a fresh one (its old parent is replaced)
      std::unique_ptr<Behavior> old = parent->releaseChild(index);
      e.unused.push_back(e.graftParents[op]->replaceChild(plan.grafts[op].index, std::move(old)));
      continue;
    }
    // A fresh subtree takes an old node's place; the old node ticked: destroyed here.
    std::unique_ptr<Behavior>& fresh = e.subtrees[op - plan.grafts.size()];
    if (!parent)
      root = std::move(fresh);
    else
      parent->replaceChild(index, std::move(fresh)).reset();
  }
  return kept;
}

}  // namespace libero
