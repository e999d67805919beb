#pragma once
// Helpers of the load tests: a location-free dump of a Document (to compare round trips),
// reading from text, and a temporary folder for include tests.
#include <libero/loader.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace libero::test {

inline void dumpNode(const NodeDef& n, int depth, std::string& out) {
  out += std::string(static_cast<std::size_t>(depth) * 2, ' ') + "<" + n.tag + ">";
  for (const auto& a : n.attributes) out += " [" + a.name + "]=[" + a.value + "]";
  out += "\n";
  for (const auto& c : n.children) dumpNode(c, depth + 1, out);
}

// Everything a Document means, without locations, path and format.
inline std::string dump(const Document& d) {
  std::string out = "main=[" + d.mainTree + "]\n";
  for (const auto& a : d.rootAttributes) out += "root [" + a.name + "]=[" + a.value + "]\n";
  for (const auto& i : d.includes) out += "include [" + i.value + "]\n";
  for (const auto& n : d.definitions) dumpNode(n, 0, out);
  return out;
}

inline std::string toXml(const Document& d) {
  std::ostringstream s;
  writeXml(d, s);
  return s.str();
}

inline std::string toYaml(const Document& d) {
  std::ostringstream s;
  writeYaml(d, s);
  return s.str();
}

// A fresh folder under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("libero-load-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string write(const std::string& relative, const std::string& text) const {
    auto p = path_ / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& relative) const { return (path_ / relative).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace libero::test
