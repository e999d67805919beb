// The public scenario API (libero/scenario.hpp): load, run, report, find files, physics.
#include "testing/scenario_data.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace libero::testing {

namespace {

std::map<std::string, PhysicsFactory>& physicsRegistry() {
  static std::map<std::string, PhysicsFactory> r;
  return r;
}

std::string fmt3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

void registerPhysics(const std::string& name, PhysicsFactory factory) {
  physicsRegistry()[name] = std::move(factory);
}

std::vector<std::string> physicsNames() {
  std::vector<std::string> out;
  for (const auto& [n, f] : physicsRegistry()) out.push_back(n);
  return out;
}

std::unique_ptr<Physics> makePhysics(const std::string& name, const PhysicsSetup& setup) {
  auto it = physicsRegistry().find(name);
  return it == physicsRegistry().end() ? nullptr : it->second(setup);
}

std::string Failure::str() const {
  std::string s = "  " + where.str() + ": " + expectation + "\n";
  s += "    failed at tick " + std::to_string(tick) + " (t = " + fmt3(time) + " s)\n";
  s += "    expected: " + expected + "\n";
  s += "    actual:   " + actual + "\n";
  s += "    active:   " + activePath + "\n";
  if (!recent.empty()) {
    s += "    recent trace:\n";
    for (const auto& e : recent) s += "      " + e + "\n";
  }
  return s;
}

std::string ScenarioResult::str() const {
  if (!errors.empty())
    return "ERROR " + (name.empty() ? file : name) + " (" + file + ")\n" + errors.str();
  std::string s = std::string(passed() ? "PASS " : "FAIL ") + name + " (" + file + ", " +
                  std::to_string(ticks) + " ticks, " + fmt3(simulated) + " s)\n";
  for (const auto& f : failures) s += f.str();
  return s;
}

Scenario::Scenario(std::unique_ptr<ScenarioData> data) : data_(std::move(data)) {}
Scenario::~Scenario() = default;

std::unique_ptr<Scenario> Scenario::parse(const std::string& text, const std::string& path,
                                          Diagnostics& diag, const ScenarioOptions& options) {
  const std::size_t before = diag.size();
  auto d = std::make_unique<ScenarioData>();
  // A value the reader rejects is left unset and the rest is built all the same, so that the
  // names the scenario uses are checked too: every error of the file at once. Not when what runs
  // is unknown: the build could only say so again.
  if (!readScenario(text, path, *d, diag) && !d->runKnown) return nullptr;
  if (!buildScenario(*d, options.registry, diag)) return nullptr;
  if (diag.size() != before) return nullptr;  // the reader's errors
  return std::unique_ptr<Scenario>(new Scenario(std::move(d)));
}

std::unique_ptr<Scenario> Scenario::load(const std::string& path, Diagnostics& diag,
                                         const ScenarioOptions& options) {
  std::ifstream in(path);
  if (!in) {
    diag.error({path, 0, 0}, "cannot open scenario file");
    return nullptr;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path, diag, options);
}

ScenarioResult Scenario::run() { return runScenario(*data_); }
const std::string& Scenario::name() const { return data_->name; }
const std::string& Scenario::file() const { return data_->file; }

ScenarioResult runScenarioFile(const std::string& path, const ScenarioOptions& options) {
  Diagnostics diag;
  auto s = Scenario::load(path, diag, options);
  if (!s) {
    ScenarioResult r;
    r.file = path;
    r.name = std::filesystem::path(path).stem().string();
    r.errors = diag;
    return r;
  }
  return s->run();
}

std::vector<std::string> findScenarioFiles(const std::vector<std::string>& paths,
                                           Diagnostics& diag) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (auto it = fs::recursive_directory_iterator(p, ec);
           !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const auto ext = it->path().extension();
        if (it->is_regular_file() && (ext == ".yaml" || ext == ".yml"))
          found.push_back(it->path().string());
      }
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      out.push_back(p);
    } else {
      diag.error({p, 0, 0}, "no such file or folder");
    }
  }
  return out;
}

namespace {
std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}
}  // namespace

void writeJUnit(const std::vector<ScenarioResult>& results, std::ostream& out) {
  int failures = 0, errors = 0;
  double time = 0;
  for (const auto& r : results) {
    if (!r.errors.empty())
      ++errors;
    else if (!r.failures.empty())
      ++failures;
    time += r.wallSeconds;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites>\n";
  out << "  <testsuite name=\"libero scenarios\" tests=\"" << results.size() << "\" failures=\""
      << failures << "\" errors=\"" << errors << "\" time=\"" << fmt3(time) << "\">\n";
  for (const auto& r : results) {
    out << "    <testcase classname=\"" << xmlEscape(r.file) << "\" name=\"" << xmlEscape(r.name)
        << "\" time=\"" << fmt3(r.wallSeconds) << "\"";
    if (r.passed()) {
      out << "/>\n";
      continue;
    }
    out << ">\n";
    if (!r.errors.empty()) {
      out << "      <error message=\"" << xmlEscape(r.errors.items().front().message) << "\">"
          << xmlEscape(r.errors.str()) << "</error>\n";
    }
    for (const auto& f : r.failures)
      out << "      <failure message=\"" << xmlEscape(f.expectation) << "\">" << xmlEscape(f.str())
          << "</failure>\n";
    out << "    </testcase>\n";
  }
  out << "  </testsuite>\n</testsuites>\n";
}

}  // namespace libero::testing
