#pragma once
#include <libero/error.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace libero {

// Turns byte offsets of a file's text into 1-based line and column.
class TextPosition {
 public:
  TextPosition(const std::string& text, std::string file) : text_(&text), file_(std::move(file)) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  SourceLocation at(std::ptrdiff_t offset) const {
    if (offset < 0) return {file_, 0, 0};
    auto it = std::upper_bound(starts_.begin(), starts_.end(), static_cast<std::size_t>(offset));
    std::size_t line = static_cast<std::size_t>(it - starts_.begin());
    // Columns count characters as editors do: UTF-8 continuation bytes do not start one.
    int column = 1;
    for (std::size_t i = starts_[line - 1]; i < static_cast<std::size_t>(offset) && i < text_->size(); ++i)
      if ((static_cast<unsigned char>((*text_)[i]) & 0xC0) != 0x80) ++column;
    return {file_, static_cast<int>(line), column};
  }
  // A 1-based line and a 0-based byte column (as yaml-cpp marks count) -> line and character column.
  SourceLocation atLineByte(int line, int byteColumn) const {
    if (line < 1 || byteColumn < 0) return {file_, 0, 0};
    if (static_cast<std::size_t>(line) > starts_.size()) return {file_, line, byteColumn + 1};
    return at(static_cast<std::ptrdiff_t>(starts_[static_cast<std::size_t>(line) - 1]) + byteColumn);
  }
  const std::string& file() const { return file_; }

 private:
  const std::string* text_;  // outlives this object: the reader's input
  std::string file_;
  std::vector<std::size_t> starts_;
};

}  // namespace libero
