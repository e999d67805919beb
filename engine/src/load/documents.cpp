// Reading files and their includes.
#include <libero/loader.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace libero {

namespace fs = std::filesystem;

Document readDocumentFile(const std::string& path, Diagnostics& diag) {
  // The type first, and only a regular file is read: an include of /dev/zero read without end.
  const std::string ext = fs::path(path).extension().string();
  const bool yaml = ext == ".yaml" || ext == ".yml";
  if (!yaml && ext != ".xml") {
    diag.error({path, 0, 0}, "unknown file type '" + ext + "'", "expected .xml, .yaml or .yml");
    return Document{path, {}, {}, {}, {}, {}, {}};
  }
  std::error_code ec;
  std::ifstream in;
  if (fs::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  if (!in.is_open()) {
    diag.error({path, 0, 0}, "cannot open file (it does not exist or is not a regular file)");
    return Document{path, {}, {}, {}, {}, {}, {}};
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return yaml ? readYaml(ss.str(), path, diag) : readXml(ss.str(), path, diag);
}

std::vector<Document> readDocuments(const std::vector<std::string>& paths, Diagnostics& diag) {
  std::vector<Document> docs;
  std::set<std::string> seen;
  struct Pending {
    std::string path;
    SourceLocation from;  // the include that asked for it; empty for a top-level file
  };
  std::vector<Pending> queue;
  for (const auto& p : paths) queue.push_back({p, {}});
  for (std::size_t i = 0; i < queue.size(); ++i) {
    Pending item = queue[i];
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(item.path, ec);
    std::string key = ec ? item.path : canonical.string();
    if (!seen.insert(key).second) continue;
    if (!fs::exists(item.path, ec)) {  // the overload that cannot throw (a name too long)
      if (item.from.line > 0)
        diag.error(item.from, "included file '" + item.path + "' does not exist");
      else
        diag.error({item.path, 0, 0}, "file does not exist");
      continue;
    }
    Document doc = readDocumentFile(item.path, diag);
    for (const auto& inc : doc.includes) {
      fs::path p = inc.value;
      if (p.is_relative()) p = fs::path(item.path).parent_path() / p;
      queue.push_back({p.lexically_normal().string(), inc.where});
    }
    docs.push_back(std::move(doc));
  }
  return docs;
}

}  // namespace libero
