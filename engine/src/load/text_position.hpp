#pragma once
#include <libero/error.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace libero {

// Turns byte offsets of a file's text into 1-based line and column.
//
// A reader asks for positions in document order (element, its attributes, its children), so
// the answer is found by walking forward from the previous one: the whole file is scanned once
// however many positions are asked. A position before the previous one (an error reported out
// of order, a YAML mark) jumps to the start of its line through a table of line starts, built
// on first need. Reading a 10,000-node tree used to search that table and recount the columns
// of the line for every element and attribute.
class TextPosition {
 public:
  TextPosition(const std::string& text, FileName file) : text_(&text), file_(file) {}

  SourceLocation at(std::ptrdiff_t offset) const {
    if (offset < 0) return {file_, 0, 0};
    const std::size_t target = std::min(static_cast<std::size_t>(offset), text_->size());
    if (target < cursor_.offset) seekLineOf(target);
    // Whole lines are skipped with memchr; only the target's own line is counted character by
    // character (this runs for every element and attribute of a file).
    const char* text = text_->data();
    const char* p = text + cursor_.offset;
    const char* end = text + target;
    while (const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p))) {
      p = static_cast<const char*>(nl) + 1;
      ++cursor_.line;
      cursor_.column = 1;
    }
    // Columns count characters as editors do: UTF-8 continuation bytes (10xxxxxx) do not start
    // one. Eight bytes a step: a byte's top bit set and the next bit clear marks one.
    for (; end - p >= 8; p += 8) cursor_.column += characters(p, 8);
    // The rest (most positions are a few bytes after the last one): one step too, when eight
    // bytes can be read, the ones past `end` masked off.
    if constexpr (std::endian::native == std::endian::little) {
      if (p < end && text + text_->size() - p >= 8) {
        cursor_.column += characters(p, static_cast<int>(end - p));
        p = end;
      }
    }
    for (; p < end; ++p) cursor_.column += (static_cast<unsigned char>(*p) & 0xC0) != 0x80;
    cursor_.offset = target;
    return {file_, cursor_.line, cursor_.column};
  }
  // A 1-based line and a 0-based byte column (as yaml-cpp marks count) -> line and character
  // column.
  SourceLocation atLineByte(int line, int byteColumn) const {
    if (line < 1 || byteColumn < 0) return {file_, 0, 0};
    const std::vector<std::size_t>& starts = lineStarts();
    if (static_cast<std::size_t>(line) > starts.size()) return {file_, line, byteColumn + 1};
    return at(static_cast<std::ptrdiff_t>(starts[static_cast<std::size_t>(line) - 1]) + byteColumn);
  }
  const FileName& file() const { return file_; }

 private:
  struct Cursor {
    std::size_t offset = 0;
    int line = 1, column = 1;
  };

  const std::vector<std::size_t>& lineStarts() const {
    if (starts_.empty()) {
      starts_.push_back(0);
      for (std::size_t i = 0; i < text_->size(); ++i)
        if ((*text_)[i] == '\n') starts_.push_back(i + 1);
    }
    return starts_;
  }
  void seekLineOf(std::size_t offset) const {
    const std::vector<std::size_t>& starts = lineStarts();
    auto it = std::upper_bound(starts.begin(), starts.end(), offset);
    const auto line = static_cast<std::size_t>(it - starts.begin());
    cursor_ = {starts[line - 1], static_cast<int>(line), 1};
  }

  // Characters among the first n (1 to 8) of the eight bytes at p: a byte with its top bit set
  // and the next one clear continues a character.
  static int characters(const char* p, int n) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    const std::uint64_t mask = n == 8 ? ~0ull : (1ull << (8 * n)) - 1;
    // One bit per continuation byte, at the bottom of its byte; the multiplication sums the
    // eight bytes into the top one. (std::popcount is a call into libgcc on the x86-64
    // baseline Debian builds for, which has no popcnt instruction.)
    const std::uint64_t marks = (w & ~(w << 1) & 0x8080808080808080ull & mask) >> 7;
    return n - static_cast<int>((marks * 0x0101010101010101ull) >> 56);
  }

  const std::string* text_;  // outlives this object: the reader's input
  FileName file_;            // interned once: every location of the file shares it
  // Caches of a const query: where the last answer was, and the line starts.
  mutable Cursor cursor_;
  mutable std::vector<std::size_t> starts_;
};

}  // namespace libero
