#pragma once
// What a tree is doing right now, for `libero tick`, traces and the scenario runner.
#include <libero/behavior.hpp>

#include <string>
#include <vector>

namespace libero {

// The nodes that are RUNNING after a tick, in pre-order. Only running nodes are descended into,
// so a Parallel contributes every running branch.
std::vector<const Behavior*> activePath(const Behavior& root);
// The same into a caller's vector (cleared first), so a caller that samples every tick can
// reuse its capacity.
void activePath(const Behavior& root, std::vector<const Behavior*>& out);

// The running path as names joined by '/', e.g. "Main/Attack/ApproachBall". Built-in
// structural nodes (Sequence, Fallback, Repeat, ...) are left out unless they were given a
// name of their own; the root, subtrees and skills always appear. Parallel running branches
// are separated by " | " ("Main/Play/ApproachBall | Main/Play/TrackBall"). Empty when the root
// is not running.
std::string describeActive(const Behavior& root);

}  // namespace libero
