#pragma once
#include <libero/error.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace libero {

// Turns byte offsets of a file's text into 1-based line and column.
class TextPosition {
 public:
  TextPosition(const std::string& text, std::string file) : file_(std::move(file)) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  SourceLocation at(std::ptrdiff_t offset) const {
    if (offset < 0) return {file_, 0, 0};
    auto it = std::upper_bound(starts_.begin(), starts_.end(), static_cast<std::size_t>(offset));
    std::size_t line = static_cast<std::size_t>(it - starts_.begin());
    return {file_, static_cast<int>(line), static_cast<int>(offset - static_cast<std::ptrdiff_t>(starts_[line - 1]) + 1)};
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::size_t> starts_;
};

}  // namespace libero
