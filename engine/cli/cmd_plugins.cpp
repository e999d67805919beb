// `libero plugins [--builtins] [--groot-model FILE]`: list every loaded plugin and every node
// kind with its ports and parameters; optionally write the Groot2 TreeNodesModel. Exits 1 when a
// plugin was refused (the reasons are on stderr), so a build script can check its plugins.
#include <libero/plugin_loader.hpp>

#include "cli/session.hpp"
#include "command.hpp"

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace libero::cli {
namespace {

// Rows of cells printed with every column as wide as its widest cell.
class Table {
 public:
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void print(std::ostream& out, const std::string& indent) const {
    std::vector<std::size_t> width;
    for (const auto& r : rows_)
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (width.size() <= i) width.resize(i + 1, 0);
        width[i] = std::max(width[i], r[i].size());
      }
    for (const auto& r : rows_) {
      std::string line = indent;
      for (std::size_t i = 0; i < r.size(); ++i) {
        line += r[i];
        if (i + 1 < r.size()) line += std::string(width[i] - r[i].size() + 2, ' ');
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << "\n";
    }
  }
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<std::vector<std::string>> rows_;
};

std::string range(const ParamSpec& p) {
  if (p.type != ValueType::Int && p.type != ValueType::Double) return "-";
  if (p.min <= -1e300 && p.max >= 1e300) return "-";
  auto num = [](double v) {
    if (v <= -1e300) return std::string("-inf");
    if (v >= 1e300) return std::string("inf");
    return formatValue(Value(v));
  };
  return "[" + num(p.min) + ", " + num(p.max) + "]";
}

// " (one of: a, b, c)" for a port with choices.
std::string choices(const PortSpec& p) {
  std::string s;
  for (const auto& c : p.choices) s += (s.empty() ? " (one of: " : ", ") + c;
  return s.empty() ? s : s + ")";
}

void printNode(std::ostream& out, const NodeManifest& m) {
  out << m.id << "  (" << toString(m.category) << ", " << m.plugin << ")\n";
  if (!m.description.empty()) out << "    " << m.description << "\n";
  if (!m.ports.empty()) {
    out << "    ports:\n";
    Table t;
    for (const auto& p : m.ports)
      t.row({std::string(toString(p.direction)), p.name, std::string(toString(p.type)),
             p.defaultValue ? "default " + *p.defaultValue : std::string("required"),
             p.description + choices(p)});
    t.print(out, "      ");
  }
  if (!m.params.empty()) {
    out << "    parameters:\n";
    Table t;
    for (const auto& p : m.params) {
      const std::string unit = p.unit.empty() ? std::string() : " " + p.unit;
      t.row({p.name, std::string(toString(p.type)), "default " + formatValue(p.defaultValue) + unit,
             range(p) == "-" ? std::string() : "range " + range(p) + unit, p.description});
    }
    t.print(out, "      ");
  }
}

int plugins(bool builtins, const std::string& grootFile) {
  Session session;
  std::ostream& out = std::cout;
  const auto& loaded = session.plugins.loaded();
  out << "Plugin folders:\n";
  for (const auto& f : session.plugins.folders()) out << "  " << f << "\n";
  out << "\nPlugins (" << loaded.size() << " loaded";
  if (!session.pluginErrors.empty())
    out << ", " << session.pluginErrors.size() << " refused, see stderr";
  out << "):\n";
  Table t;
  for (const auto& p : loaded)
    t.row({p.name, p.liberoVersion, p.platform ? "platform" : "skills",
           std::to_string(p.nodes.size()) + (p.nodes.size() == 1 ? " node" : " nodes"), p.file});
  if (t.empty()) out << "  (none)\n";
  t.print(out, "  ");

  out << "\nNodes:\n";
  for (const auto& [id, kind] : session.registry.kinds()) {
    if (!builtins && kind.manifest.plugin == "builtin") continue;
    out << "\n";
    printNode(out, kind.manifest);
  }

  if (!grootFile.empty()) {
    std::ofstream file(grootFile);
    file << writeGrootModel(session.registry, builtins);
    if (!file) throw std::runtime_error("cannot write " + grootFile);
    out << "\nGroot2 node model written to " << grootFile << "\n";
  }
  return session.pluginErrors.empty() ? 0 : 1;
}

const CommandRegistration reg{
    {"plugins", "List loaded plugins, their skills, ports and parameters", [](CLI::App& sub) {
       auto builtins = std::make_shared<bool>(false);
       auto groot = std::make_shared<std::string>();
       sub.add_flag("--builtins", *builtins, "include the engine's built-in nodes");
       sub.add_option("--groot-model", *groot, "write a Groot2 TreeNodesModel XML file");
       return [builtins, groot] { return plugins(*builtins, *groot); };
     }}};

}  // namespace
}  // namespace libero::cli
