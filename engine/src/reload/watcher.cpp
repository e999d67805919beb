#include "reload/watcher.hpp"

namespace libero {

void FileWatcher::stat(File& f) {
  std::error_code ec;
  f.time = std::filesystem::last_write_time(f.path, ec);
  f.exists = !ec;
  f.size = f.exists ? std::filesystem::file_size(f.path, ec) : 0;
  if (ec) f.size = 0;
}

void FileWatcher::add(const std::string& path) {
  for (const auto& f : files_)
    if (f.path == path) return;
  File f{path};
  stat(f);
  files_.push_back(std::move(f));
}

std::vector<std::string> FileWatcher::changed() {
  std::vector<std::string> out;
  for (auto& f : files_) {
    File now{f.path};
    stat(now);
    if (now.exists != f.exists || now.time != f.time || now.size != f.size) {
      out.push_back(f.path);
      f = std::move(now);
    }
  }
  return out;
}

}  // namespace libero
