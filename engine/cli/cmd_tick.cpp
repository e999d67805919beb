// `libero tick FILE --world WORLD.yaml --ticks N`: run a behaviour against a scripted world
// and print, per tick, the status, the active path, the state machines' activation graph and
// every status change.
#include <libero/agent.hpp>
#include <libero/trace.hpp>

#include "cli/scripted_world.hpp"
#include "fsm/activation_graph.hpp"
#include "cli/session.hpp"
#include "command.hpp"

#include <cstdio>
#include <iostream>

namespace libero::cli {
namespace {

// Collects the status changes of one tick for printing.
class ChangeLog final : public TraceSink {
 public:
  void status(const NodeInfo& node, Status from, Status to) override {
    lines.push_back("    " + node.path + ": " + std::string(toString(from)) + " -> " + std::string(toString(to)));
  }
  void transition(const NodeInfo& option, std::string_view from, std::string_view to, std::string_view reason) override {
    lines.push_back("    " + option.path + ": state " + std::string(from) + " -> " + std::string(to) +
                    (reason.empty() ? "" : "  (" + std::string(reason) + ")"));
  }
  void intention(const NodeInfo& arb, std::string_view from, std::string_view to, std::string_view reason) override {
    lines.push_back("    " + arb.path + ": intention " + std::string(from.empty() ? "-" : from) + " -> " +
                    std::string(to.empty() ? "-" : to) + (reason.empty() ? "" : "  (" + std::string(reason) + ")"));
  }
  void error(const NodeInfo* node, std::string_view message) override {
    lines.push_back("    error " + (node ? node->path + ": " : std::string()) + std::string(message));
  }
  std::vector<std::string> lines;
};

// The deepest running nodes, as paths, with their detail (state, intention) where they have one.
std::string activePaths(const Behavior& root) {
  std::string out;
  std::vector<const Behavior*> stack{&root};
  while (!stack.empty()) {
    const Behavior* b = stack.back();
    stack.pop_back();
    bool runningChild = false;
    for (const auto& c : b->children())
      if (c->status() == Status::Running) runningChild = true;
    if (b->status() == Status::Running && !runningChild) {
      out += (out.empty() ? "" : ", ") + b->info().path;
    }
    for (auto it = b->children().rbegin(); it != b->children().rend(); ++it) stack.push_back(it->get());
  }
  return out.empty() ? "-" : out;
}

// CABSL's activation graph of this tick: one line per option called, indented by its depth,
// with its state, times and the arguments that differ from their default, and its variables.
void printActivationGraph(const Behavior& root, const Blackboard& bb) {
  for (const ActivationEntry& e : activationGraph(root, &bb)) {
    std::string args;
    for (const auto& a : e.arguments) args += (args.empty() ? "  " : ", ") + a;
    std::printf("  %*soption %s: %s (option %.2f s, state %.2f s)%s\n", 2 * e.depth, "", e.option.c_str(),
                e.state.c_str(), e.optionTime, e.stateTime, args.c_str());
  }
}

int tick(const std::string& file, const std::string& worldFile, int ticks, double rate, const std::string& main) {
  Session session;
  Diagnostics diag;
  ScriptedWorld world;
  if (!worldFile.empty() && !world.load(worldFile, session.schema, diag)) {
    std::cerr << diag.str();
    return 1;
  }
  auto program = session.build({file}, main, diag);
  if (!program) {
    std::cerr << diag.str();
    return 1;
  }
  if (!world.check(session.schema, diag)) {
    std::cerr << diag.str();
    return 1;
  }
  Agent agent(session.schema, session.params, world.seed());
  agent.setProgram(program);
  const double dt = 1.0 / (world.rate() > 0 ? world.rate() : rate);
  std::printf("%s: %s, %zu nodes, %d ticks at %.0f Hz\n", file.c_str(), program->mainId().c_str(),
              program->nodes().size(), ticks, 1.0 / dt);
  Status last = Status::Idle;
  for (int t = 0; t < ticks; ++t) {
    world.apply(t, agent.blackboard());
    ChangeLog log;
    Status s = agent.tick(t * dt, nullptr, &log);
    std::printf("tick %-4d t=%6.2fs  %-8s %s\n", t, t * dt, std::string(toString(s)).c_str(),
                agent.root() ? activePaths(*agent.root()).c_str() : "-");
    if (agent.root()) printActivationGraph(*agent.root(), agent.blackboard());
    for (const auto& l : log.lines) std::printf("%s\n", l.c_str());
    last = s;
  }
  return last == Status::Failure ? 3 : 0;
}

const CommandRegistration reg{
    {"tick", "Run a behaviour against a scripted world and print what it does, tick by tick",
     [](CLI::App& sub) {
       struct Opts {
         std::string file, world, main;
         int ticks = 10;
         double rate = 30;
       };
       auto o = std::make_shared<Opts>();
       sub.add_option("file", o->file, "the tree, state machine or arbitrator file")->required();
       sub.add_option("--world", o->world, "YAML file of blackboard values per tick (docs/cli.md)");
       sub.add_option("--ticks", o->ticks, "number of ticks")->default_val(10);
       sub.add_option("--rate", o->rate, "ticks per second when the world file sets none")->default_val(30);
       sub.add_option("--main", o->main, "the definition to run (default: the file's main tree)");
       return [o] { return tick(o->file, o->world, o->ticks, o->rate, o->main); };
     }}};

}  // namespace
}  // namespace libero::cli
