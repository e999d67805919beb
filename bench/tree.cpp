// Behaviour-tree tick cost, load/build time and memory (docs/trees.md, "Performance").
//
// Trees are generated: N nodes in heap layout with fan-out 10 (node i's children are
// 10i+1 .. 10i+10), inner nodes are Sequences, leaves are BenchCopy skills that read the double
// entry {in_k} and write {out_k}. Every tick visits every node. The baseline ticks the same leaf
// objects from a flat array, so the ratio shows what the tree structure itself costs.
#include <benchmark/benchmark.h>
#include <libero/loader.hpp>
#include <libero/program.hpp>
#include <libero/registry.hpp>

#include "support/heap_count.hpp"

#include <pugixml.hpp>

#include <malloc.h>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using namespace libero;

// Allocations and bytes asked of operator new, and bytes live in malloc, since construction.
struct HeapDelta {
  test::HeapCount count;
  std::size_t live0 = mallinfo2().uordblks;
  std::size_t allocs() const { return count.allocations(); }
  std::size_t bytes() const { return count.bytes(); }
  std::size_t live() const { return mallinfo2().uordblks - live0; }
};

// The bench leaf: out = in + 1.
class BenchCopy final : public SyncSkill {
 public:
  explicit BenchCopy(NodeConfig& c)
      : SyncSkill(c), in_(c.input<double>("in")), out_(c.output<double>("out")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    out_.set(ctx, in_.get(ctx) + 1.0);
    return Status::Success;
  }
  Input<double> in_;
  Output<double> out_;
};

Registry makeRegistry() {
  Registry r;
  registerBuiltinNodes(r);
  NodeManifest m{"BenchCopy", NodeCategory::Action, "out = in + 1", {}, {}, "bench", 0, 0};
  m.ports = {inputPort("in", ValueType::Double), outputPort("out", ValueType::Double)};
  r.addSkill<BenchCopy>(m);
  return r;
}

const Registry& registry() {
  static const Registry r = makeRegistry();
  return r;
}

// Where the generated tree claims to come from: a path as long as a robot's real ones, so that
// the cost of carrying file names in source locations shows.
const std::string kPath = "/home/nao/libero/trees/generated/bench_tree.xml";

std::string treeXml(int n) {
  std::string xml =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n<BehaviorTree ID=\"Main\">\n";
  int leaf = 0;
  auto emit = [&](auto&& self, int i) -> void {
    const int first = 10 * i + 1;
    if (first >= n) {
      xml += "<BenchCopy in=\"{in_" + std::to_string(leaf) + "}\" out=\"{out_" +
             std::to_string(leaf) + "}\"/>\n";
      ++leaf;
      return;
    }
    xml += "<Sequence>\n";
    for (int c = first; c < first + 10 && c < n; ++c) self(self, c);
    xml += "</Sequence>\n";
  };
  emit(emit, 0);
  xml += "</BehaviorTree>\n</root>\n";
  return xml;
}

// One built, instantiated tree ready to tick.
struct Bench {
  explicit Bench(int n) : xml(treeXml(n)) {
    Diagnostics diag;
    Document doc = readXml(xml, kPath, diag);
    program = buildProgram(registry(), schema, params, {doc}, "", diag);
    if (!program) {
      std::fprintf(stderr, "%s\n", diag.str().c_str());
      std::abort();
    }
    blackboard = std::make_unique<Blackboard>(schema);
    values = Parameters(params);
    root = program->instantiate();
    for (const auto& key : schema.keys())
      if (key.rfind("in_", 0) == 0) blackboard->set<double>(schema.find(key), 1.0);
    ctx.blackboard = blackboard.get();
    ctx.params = &values;
    ctx.motion = &motion;
    forEachNode(*root, [&](const Behavior& b, int) {
      ++nodes;
      if (b.children().empty()) leaves.push_back(const_cast<Behavior*>(&b));
    });
  }
  void tick() {
    Status s = root->tick(ctx);
    if (isCompleted(s)) root->reset();
    ctx.time += 0.01;
  }

  std::string xml;
  BlackboardSchema schema;
  ParamTable params;
  std::shared_ptr<const Program> program;
  std::unique_ptr<Blackboard> blackboard;
  Parameters values;
  MotionCommand motion;
  TickContext ctx;
  std::unique_ptr<Behavior> root;
  std::size_t nodes = 0;
  std::vector<Behavior*> leaves;
};

void BM_TreeTick(benchmark::State& state) {
  Bench b(static_cast<int>(state.range(0)));
  for (int i = 0; i < 10; ++i) b.tick();  // warm up: string capacities, first writes
  HeapDelta heap;
  constexpr int kProbe = 1000;
  for (int i = 0; i < kProbe; ++i) b.tick();
  const double allocsPerTick = static_cast<double>(heap.allocs()) / kProbe;
  for (auto _ : state) {
    b.tick();
    benchmark::ClobberMemory();
  }
  state.counters["nodes"] = static_cast<double>(b.nodes);
  state.counters["per_node"] =
      benchmark::Counter(static_cast<double>(state.iterations() * b.nodes),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["allocs_per_tick"] = allocsPerTick;
}
BENCHMARK(BM_TreeTick)->Arg(1000)->Arg(10000);

// Baseline: the same leaves ticked from a flat array (no control nodes at all).
void BM_FlatLeaves(benchmark::State& state) {
  Bench b(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (Behavior* leaf : b.leaves) {
      leaf->tick(b.ctx);
      leaf->reset();
    }
    benchmark::ClobberMemory();
  }
  state.counters["leaves"] = static_cast<double>(b.leaves.size());
  state.counters["per_leaf"] =
      benchmark::Counter(static_cast<double>(state.iterations() * b.leaves.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FlatLeaves)->Arg(1000)->Arg(10000);

// Baseline of the reader: pugixml parsing the same text into its own DOM, nothing else (in
// place, in a copy of the text, as the reader does).
void BM_PugixmlParse(benchmark::State& state) {
  const std::string xml = treeXml(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::string buffer = xml;
    pugi::xml_document doc;
    benchmark::DoNotOptimize(doc.load_buffer_inplace(buffer.data(), buffer.size()));
  }
}
BENCHMARK(BM_PugixmlParse)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_ReadXml(benchmark::State& state) {
  const std::string xml = treeXml(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Diagnostics diag;
    benchmark::DoNotOptimize(readXml(xml, kPath, diag));
  }
  Diagnostics diag;
  HeapDelta heap;
  Document doc = readXml(xml, kPath, diag);
  state.counters["allocs_per_node"] =
      static_cast<double>(heap.allocs()) / static_cast<double>(state.range(0));
}
BENCHMARK(BM_ReadXml)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_BuildProgram(benchmark::State& state) {
  const std::string xml = treeXml(static_cast<int>(state.range(0)));
  Diagnostics diag;
  const std::vector<Document> docs{readXml(xml, kPath, diag)};
  for (auto _ : state) {
    auto schema = std::make_unique<BlackboardSchema>();
    auto params = std::make_unique<ParamTable>();
    auto program = buildProgram(registry(), *schema, *params, docs, "", diag);
    benchmark::DoNotOptimize(program.get());
    state.PauseTiming();  // the figure is the time until the program is ready, not its teardown
    program.reset();
    schema.reset();
    params.reset();
    state.ResumeTiming();
  }
  // What a program and its schema keep on the heap, measured once outside the timing.
  BlackboardSchema schema;
  ParamTable params;
  HeapDelta heap;
  auto program = buildProgram(registry(), schema, params, docs, "", diag);
  const std::size_t programBytes = heap.live();
  state.counters["program_bytes_per_node"] =
      static_cast<double>(programBytes) / static_cast<double>(state.range(0));
  state.counters["allocs_per_node"] =
      static_cast<double>(heap.allocs()) / static_cast<double>(state.range(0));
  // One robot's blackboard for it (every slot of the schema), on top of the program.
  HeapDelta board;
  Blackboard blackboard(schema);
  state.counters["blackboard_bytes_per_node"] =
      static_cast<double>(board.live()) / static_cast<double>(state.range(0));
  // And its instance: all that one robot needs to run the tree (the target is 300 B a node), the
  // sum of the program, the blackboard and BM_Instantiate's live_bytes_per_node.
  auto root = program->instantiate();
  state.counters["robot_bytes_per_node"] =
      static_cast<double>(heap.live()) / static_cast<double>(state.range(0));
}
BENCHMARK(BM_BuildProgram)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_Instantiate(benchmark::State& state) {
  Bench b(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(b.program->instantiate());
  HeapDelta heap;
  auto root = b.program->instantiate();
  state.counters["bytes_per_node"] =
      static_cast<double>(heap.bytes()) / static_cast<double>(b.nodes);
  state.counters["live_bytes_per_node"] =
      static_cast<double>(heap.live()) / static_cast<double>(b.nodes);
}
BENCHMARK(BM_Instantiate)->Arg(10000)->Unit(benchmark::kMillisecond);

// The whole load of a file's text, read and build, until the program is ready to instantiate
// (its teardown is not timed). With coldHeap, the process returns its free memory to the system
// before each load, as the first load of a fresh process finds it: every page the load touches is
// then a page fault, which on this machine kind costs ~15 us. The other figures keep the heap
// warm (see main).
void loadBuild(benchmark::State& state, bool coldHeap) {
  const std::string xml = treeXml(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Diagnostics diag;
    auto schema = std::make_unique<BlackboardSchema>();
    auto params = std::make_unique<ParamTable>();
    auto docs = std::make_unique<std::vector<Document>>();
    docs->push_back(readXml(xml, kPath, diag));
    auto program = buildProgram(registry(), *schema, *params, *docs, "", diag);
    benchmark::DoNotOptimize(program.get());
    state.PauseTiming();
    program.reset();
    docs.reset();
    schema.reset();
    params.reset();
    if (coldHeap) malloc_trim(0);
    state.ResumeTiming();
  }
}
// The figure.
void BM_LoadBuild(benchmark::State& state) { loadBuild(state, false); }
BENCHMARK(BM_LoadBuild)->Arg(10000)->Unit(benchmark::kMillisecond);
void BM_LoadBuildColdHeap(benchmark::State& state) { loadBuild(state, true); }
BENCHMARK(BM_LoadBuildColdHeap)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

// Load figures are taken with a warm heap, as in a running match that reloads a file: memory a
// previous load freed is reused instead of being returned to the system and faulted in again
// (glibc's default trims the heap top and unmaps large blocks on every free). Without this the
// figures measure the kernel's page faults and vary threefold with the benchmarks run before.
int main(int argc, char** argv) {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 1 << 25);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
