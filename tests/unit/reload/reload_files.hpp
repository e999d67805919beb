#pragma once
// A scratch directory for reload tests: files written there look edited to the reloader's
// watcher even within one tick of the file system clock.
#include <unistd.h>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace libero::test {

struct ReloadFiles {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("libero-reload-" + std::to_string(::getpid()) + "-" +
                               std::to_string(reinterpret_cast<std::uintptr_t>(this)));
  ReloadFiles() { std::filesystem::create_directories(dir); }
  ~ReloadFiles() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  // Writes and moves the file time forward a second, so that the change is always seen.
  std::string write(const std::string& name, const std::string& text) {
    auto p = dir / name;
    const bool existed = std::filesystem::exists(p);
    auto t = existed ? std::filesystem::last_write_time(p)
                     : std::filesystem::file_time_type::clock::now();
    std::ofstream(p) << text;
    if (existed) std::filesystem::last_write_time(p, t + std::chrono::seconds(1));
    return p.string();
  }
};

}  // namespace libero::test
