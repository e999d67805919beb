// `libero match`: the shipped team against the baseline on the sim2d simulator, with a
// progress line, statistics at the end, and optionally a video and a snapshot.
#include <libero/control.hpp>
#include <libero/match.hpp>
#include <libero/plugin_loader.hpp>
#include <libero/reloader.hpp>

#include "cli/field_renderer.hpp"
#include "cli/match_stats.hpp"
#include "cli/session.hpp"
#include "command.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

namespace libero::cli {
namespace {

struct MatchOptions {
  std::string home = LIBERO_SOURCE_DIR "/roles/libero.yaml";
  std::string away = LIBERO_SOURCE_DIR "/roles/baseline.yaml";
  std::string simConfig, video, snapshot, control;
  std::uint64_t seed = 1;
  double halfDuration = 600;
  int robots = 5;
  double speed = 0;  // 0: as fast as possible; 1: real time
  bool quiet = false;
  bool watch = true;
};

std::vector<RobotLabel> labels(std::vector<TeamRuntime*>& teams) {
  std::vector<RobotLabel> out;
  for (TeamRuntime* t : teams)
    for (auto& r : t->robots())
      out.push_back({t->side(), r.number, t->def().roles.at(r.role).name,
                     r.agent->root() ? activeSkill(*r.agent->root()) : std::string()});
  return out;
}

bool loadTeamFile(const std::string& path, int side, Session& session, int robots,
                  std::unique_ptr<TeamRuntime>& out, std::uint64_t seed, Diagnostics& diag) {
  TeamDef def;
  if (!loadTeam(path, def, diag)) return false;
  if (static_cast<int>(def.robots.size()) < robots) {
    diag.error({path, 0, 0}, "the team lists " + std::to_string(def.robots.size()) +
                                 " robots, the match needs " + std::to_string(robots));
    return false;
  }
  def.robots.resize(static_cast<std::size_t>(robots));
  out = std::make_unique<TeamRuntime>(side, std::move(def), session.registry);
  return out->build(diag, seed);
}

int runMatch(const MatchOptions& o) {
  Session session;
  Diagnostics diag;
  std::unique_ptr<TeamRuntime> home, away;
  bool ok = loadTeamFile(o.home, 0, session, o.robots, home, o.seed, diag);
  ok = loadTeamFile(o.away, 1, session, o.robots, away, o.seed, diag) && ok;
  if (!ok) {
    std::cerr << diag.str();
    return 1;
  }
  PlatformConfig pc;
  pc.seed = o.seed;
  pc.configPath = o.simConfig;
  pc.robotsPerTeam = o.robots;
  pc.options["half_duration"] = std::to_string(o.halfDuration);
  auto platform = session.plugins.createPlatform("sim2d", pc, session.registry, diag);
  if (!platform) {
    std::cerr << diag.str();
    return 1;
  }
  std::vector<TeamRuntime*> teams{home.get(), away.get()};
  Match match(*platform, teams);
  const std::string n0 = home->def().name, n1 = away->def().name;

  FieldRenderer renderer;
  cv::VideoWriter video;
  if (!o.video.empty()) {
    std::filesystem::path p(o.video);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    // Every second cycle: 15 frames per second of match time is smooth enough and halves the
    // cost of encoding.
    video.open(o.video, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 0.5 / platform->period(),
               renderer.frameSize());
    if (!video.isOpened()) {
      std::cerr << "libero match: cannot write video " << o.video
                << " (no mp4 encoder in this OpenCV?)\n";
      return 1;
    }
  }
  const bool pictures = video.isOpened() || !o.snapshot.empty();
  MatchStats stats;
  FieldView view;
  const double dt = platform->period();
  const auto start = std::chrono::steady_clock::now();
  auto lastPrint = start;
  long cycles = 0;
  // Edits of the teams' trees, role and tactics files are rebuilt on the reloader's worker thread
  // and go live at the next tick boundary (docs/reload.md);
  // commands arrive on the control socket (docs/team.md, `libero ctl`). Both are polled
  // between cycles, never during a tick.
  Reloader reloader(teams);
  if (o.watch)
    for (const auto& f : session.luaSkills) reloader.watchLuaSkill(f, diag);  // on the plugin path
  MatchControl control(match);
  std::ostringstream reloadNews;  // what a reload reports, printed above the progress line
  control.reload = [&](std::string& m) { return reloader.reloadAll(m, reloadNews); };
  ControlServer server;
  if (!o.control.empty()) {
    std::string error;
    if (!server.open(o.control, error)) {
      std::cerr << "libero match: control socket: " << error << "\n";
      return 1;
    }
  }
  while (!match.finished()) {
    if (!o.control.empty())
      server.poll([&](const std::string& line) { return control.execute(line); });
    if (o.watch) reloader.poll(reloadNews);
    if (reloadNews.tellp() > 0) {
      // Over the progress line, which --quiet does not write.
      if (o.quiet)
        std::fputs(reloadNews.str().c_str(), stderr);
      else
        std::fprintf(stderr, "\r%78s\r%s", "", reloadNews.str().c_str());
      reloadNews.str({});
    }
    if (!control.runCycle()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    match.cycle();
    ++cycles;
    platform->view(view);
    stats.observe(view, dt);
    if (view.gameState == GameState::Playing)
      for (TeamRuntime* t : teams)
        for (auto& r : t->robots())
          if (r.agent->root())
            stats.roleTime(t->side(), t->def().roles.at(r.role).name,
                           highLevelState(*r.agent->root()), dt);
    if (pictures && (cycles % 2 == 0 || match.finished())) {
      const cv::Mat& frame = renderer.frame(view, labels(teams), n0, n1);
      if (video.isOpened()) video.write(frame);
    }
    auto now = std::chrono::steady_clock::now();
    double wall = std::chrono::duration<double>(now - start).count();
    if (o.speed > 0) {
      double ahead = view.time / o.speed - wall;
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
    if (!o.quiet && now - lastPrint > std::chrono::milliseconds(250)) {
      lastPrint = now;
      std::fprintf(stderr, "\r  t=%6.1fs  half %d  %s %d : %d %s   speed x%.0f   ", view.time,
                   view.half, n0.c_str(), view.score[0], view.score[1], n1.c_str(),
                   wall > 0 ? view.time / wall : 0.0);
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.quiet) std::fprintf(stderr, "\r%78s\r", "");
  std::printf("%s %d : %d %s   (seed %llu, %.0f s simulated in %.2f s wall, %ld cycles)\n\n",
              n0.c_str(), view.score[0], view.score[1], n1.c_str(),
              static_cast<unsigned long long>(o.seed), view.time, wall, cycles);
  std::printf("%s", stats.report(n0, n1).c_str());
  if (video.isOpened()) {
    video.release();
    std::printf("\nvideo: %s\n", o.video.c_str());
  }
  if (!o.snapshot.empty()) {
    std::filesystem::path p(o.snapshot);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    cv::imwrite(o.snapshot, renderer.snapshot());
    std::printf("snapshot: %s\n", o.snapshot.c_str());
  }
  return 0;
}

const CommandRegistration reg{
    {"match",
     "Play a match on the sim2d simulator (default: the shipped team against the baseline)",
     [](CLI::App& sub) {
       auto o = std::make_shared<MatchOptions>();
       sub.add_option("--home", o->home, "team file of the team attacking +x")
           ->capture_default_str();
       sub.add_option("--away", o->away, "team file of the other team")->capture_default_str();
       sub.add_option("--seed", o->seed, "random seed: the same seed gives the same match")
           ->capture_default_str();
       sub.add_option("--half", o->halfDuration, "seconds of playing time per half")
           ->check(atLeast(0, true))
           ->capture_default_str();
       sub.add_option("--robots", o->robots, "robots per team (1-7)")
           ->check(CLI::Range(1, 7))
           ->capture_default_str();
       sub.add_option("--speed", o->speed,
                      "simulated seconds per wall second; 0 = as fast as possible")
           ->check(atLeast(0))
           ->capture_default_str();
       sub.add_option("--sim-config", o->simConfig, "sim2d settings (YAML; docs/sim2d.md)");
       sub.add_option("--video", o->video, "write a video of the match (e.g. out/match.mp4)");
       sub.add_option("--snapshot", o->snapshot,
                      "write the final frame with heat maps (e.g. out/match.png)");
       sub.add_flag("--quiet", o->quiet, "no progress line");
       CLI::Option* control =
           sub.add_option("--control", o->control,
                          "listen for `libero ctl` commands on this socket; alone: on the "
                          "default one, which `libero ctl` uses without --socket (docs/team.md)")
               ->expected(0, 1);
       sub.add_flag("!--no-watch", o->watch, "do not reload edited trees, role and tactics files");
       return [o, control] {
         if (control->count() > 0 && o->control.empty()) o->control = ControlServer::defaultPath();
         return runMatch(*o);
       };
     }}};

}  // namespace
}  // namespace libero::cli
