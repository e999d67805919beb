// `libero tick FILE --world WORLD.yaml --ticks N`: run a behaviour against a scripted world
// and print, per tick, the status, the active path, the state machines' activation graph and
// every status change. --watch: in real time, reloading the files on save.
#include <libero/agent.hpp>
#include <libero/match.hpp>
#include <libero/reloader.hpp>
#include <libero/trace.hpp>

#include "cli/scripted_world.hpp"
#include "cli/session.hpp"
#include "command.hpp"
#include "fsm/activation_graph.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

namespace libero::cli {
namespace {

// Collects the status changes of one tick for printing.
class ChangeLog final : public TraceSink {
 public:
  void status(const NodeInfo& node, Status from, Status to) override {
    lines.push_back("    " + node.path() + ": " + std::string(toString(from)) + " -> " +
                    std::string(toString(to)));
  }
  void transition(const NodeInfo& option, std::string_view from, std::string_view to,
                  std::string_view reason) override {
    lines.push_back("    " + option.path() + ": state " + std::string(from) + " -> " +
                    std::string(to) + (reason.empty() ? "" : "  (" + std::string(reason) + ")"));
  }
  void intention(const NodeInfo& arb, std::string_view from, std::string_view to,
                 std::string_view reason) override {
    lines.push_back("    " + arb.path() + ": intention " + std::string(from.empty() ? "-" : from) +
                    " -> " + std::string(to.empty() ? "-" : to) +
                    (reason.empty() ? "" : "  (" + std::string(reason) + ")"));
  }
  void error(const NodeInfo* node, std::string_view message) override {
    lines.push_back("    error " + (node ? node->path() + ": " : std::string()) +
                    std::string(message));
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
      out.append(out.empty() ? "" : ", ").append(b->info().path());
    }
    for (auto it = b->children().rbegin(); it != b->children().rend(); ++it)
      stack.push_back(it->get());
  }
  return out.empty() ? "-" : out;
}

struct TickOptions {
  std::string file, world, main;
  int ticks = 10;
  double rate = 30;
  bool watch = false;
};

// CABSL's activation graph of this tick: one line per option called, indented by its depth,
// with its state, times and the arguments that differ from their default, and its variables.
void printActivationGraph(const Behavior& root, const Blackboard& bb) {
  for (const ActivationEntry& e : activationGraph(root, &bb)) {
    std::string args;
    for (const auto& a : e.arguments) args += (args.empty() ? "  " : ", ") + a;
    std::printf("  %*soption %s: %s (option %.2f s, state %.2f s)%s\n", 2 * e.depth, "",
                e.option.c_str(), e.state.c_str(), e.optionTime, e.stateTime, args.c_str());
  }
}

void printTick(int t, double dt, Status s, Agent& agent, const ChangeLog& log) {
  std::printf("tick %-4d t=%6.2fs  %-8s %s\n", t, t * dt, std::string(toString(s)).c_str(),
              agent.root() ? activePaths(*agent.root()).c_str() : "-");
  if (agent.root()) printActivationGraph(*agent.root(), agent.blackboard());
  for (const auto& l : log.lines) std::printf("%s\n", l.c_str());
  std::fflush(stdout);
}

int tick(const TickOptions& o) {
  Session session;
  Diagnostics diag;
  ScriptedWorld world;
  // A one-robot team, so that the reloader can watch and swap the program (--watch).
  TeamDef def;
  def.name = "tick";
  RoleDef role;
  role.name = "tick";
  role.behavior = o.file;
  role.main = o.main;
  def.roles["tick"] = role;
  def.robots.push_back({1, "tick", {}});
  TeamRuntime team(0, def, session.registry);
  if (!o.world.empty() && !world.load(o.world, team.schema(), diag)) {
    std::cerr << diag.str();
    return 1;
  }
  if (!team.build(diag) || !world.check(team.schema(), diag)) {
    std::cerr << diag.str();
    return 1;
  }
  auto program = team.program("tick");
  TeamRobot& robot = team.robots().front();
  robot.agent =
      std::make_unique<Agent>(team.schema(), team.params(), world.seed());  // the world's seed
  robot.agent->setProgram(program);
  Agent& agent = *robot.agent;
  const double dt = 1.0 / (world.rate() > 0 ? world.rate() : o.rate);
  std::printf("%s: %s, %zu nodes, %d ticks at %.0f Hz%s\n", o.file.c_str(),
              program->mainId().c_str(), program->nodes().size(), o.ticks, 1.0 / dt,
              o.watch ? ", in real time, watching its files" : "");
  // --watch: ticks keep real time; after the last one the run waits for a save, then ticks as
  // many again (the world keeps its last values). Edits go live at the next tick boundary.
  std::unique_ptr<Reloader> reloader;
  if (o.watch) reloader = std::make_unique<Reloader>(std::vector<TeamRuntime*>{&team});
  auto next = std::chrono::steady_clock::now();
  Status last = Status::Idle;
  for (int t = 0, end = o.ticks;; ++t) {
    if (t == end) {
      if (!reloader) break;
      std::fprintf(stderr, "libero tick: waiting for a change of %s (Ctrl-C ends)\n",
                   o.file.c_str());
      while (!reloader->poll(std::cerr)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      end += o.ticks;
      next = std::chrono::steady_clock::now();
    } else if (reloader) {
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(dt));
      std::this_thread::sleep_until(next);
      reloader->poll(std::cerr);
    }
    world.apply(t, agent.blackboard());
    ChangeLog log;
    last = agent.tick(t * dt, nullptr, &log);
    printTick(t, dt, last, agent, log);
  }
  return last == Status::Failure ? 3 : 0;
}

const CommandRegistration reg{
    {"tick", "Run a behaviour against a scripted world and print what it does, tick by tick",
     [](CLI::App& sub) {
       auto o = std::make_shared<TickOptions>();
       sub.add_option("file", o->file, "the tree, state machine or arbitrator file")->required();
       sub.add_option("--world", o->world, "YAML file of blackboard values per tick (docs/cli.md)");
       sub.add_option("--ticks", o->ticks, "number of ticks")->check(atLeast(0))->default_val(10);
       sub.add_option("--rate", o->rate, "ticks per second when the world file sets none")
           ->check(atLeast(0, true))
           ->default_val(30);
       sub.add_option("--main", o->main, "the definition to run (default: the file's main tree)");
       sub.add_flag("--watch", o->watch,
                    "tick in real time, reload the files on save (docs/reload.md); after the last "
                    "tick wait for a "
                    "save and tick as many again");
       return [o] { return tick(*o); };
     }}};

}  // namespace
}  // namespace libero::cli
