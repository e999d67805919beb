#pragma once
// Watches files by polling their modification time and size (docs/reload.md): portable, no
// inotify descriptors to manage, and cheap (one stat per file) when called every ~0.2 s
// between cycles.
#include <filesystem>
#include <string>
#include <vector>

namespace libero {

class FileWatcher {
 public:
  // Starts watching `path` (its current state is the baseline). Adding twice is harmless.
  void add(const std::string& path);
  void clear() { files_.clear(); }
  // The watched files whose time or size changed (or that appeared or vanished) since the last
  // call or add; their new state becomes the baseline.
  std::vector<std::string> changed();
  std::size_t size() const { return files_.size(); }

 private:
  struct File {
    std::string path;
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool exists = false;
  };
  static void stat(File& f);
  std::vector<File> files_;
};

}  // namespace libero
