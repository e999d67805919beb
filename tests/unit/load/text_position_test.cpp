// TextPosition answers positions asked in any order the same: readers ask in document order (a
// forward walk), errors and YAML marks may ask out of order (a jump through the line starts).
#include <catch2/catch.hpp>

#include "load/text_position.hpp"

using namespace libero;

namespace {
std::string loc(const SourceLocation& w) {
  return std::to_string(w.line) + ":" + std::to_string(w.column);
}
}  // namespace

TEST_CASE("Text positions are the same asked forwards, backwards or by line and byte",
          "[load][location]") {
  // Offsets: a0 b1 \n2 c3 d4 \n5 é6-7 x8 \n9 ("é" is two bytes, one column)
  const std::string text = "ab\ncd\n\xC3\xA9x\n";
  TextPosition forward(text, "f.xml");
  CHECK(loc(forward.at(0)) == "1:1");
  CHECK(loc(forward.at(1)) == "1:2");
  CHECK(loc(forward.at(2)) == "1:3");  // the newline itself is on its line
  CHECK(loc(forward.at(3)) == "2:1");
  CHECK(loc(forward.at(9)) == "3:3");    // after "éx"
  CHECK(loc(forward.at(8)) == "3:2");    // backwards: x, after the two bytes of é
  CHECK(loc(forward.at(7)) == "3:2");    // inside é: a continuation byte starts no column
  CHECK(loc(forward.at(4)) == "2:2");    // backwards to an earlier line
  CHECK(loc(forward.at(100)) == "4:1");  // past the end: the end of the text
  CHECK(forward.at(-1).line == 0);

  TextPosition backward(text, "f.xml");
  CHECK(loc(backward.at(9)) == "3:3");
  CHECK(loc(backward.at(0)) == "1:1");
  CHECK(loc(backward.atLineByte(3, 3)) == "3:3");  // yaml-cpp: line 3, byte column 3 -> after "éx"
  CHECK(loc(backward.atLineByte(2, 0)) == "2:1");
  CHECK(loc(backward.atLineByte(9, 4)) == "9:5");  // a line past the end keeps the mark
  CHECK(backward.at(0).file == "f.xml");
}

// Columns are counted eight bytes a step, and the last few bytes of a step masked off: every
// offset of lines with characters of one to four bytes gives the column a character-by-character
// count gives, asked every byte (short steps), every 13th byte (whole words and a tail) and up to
// the text's last bytes (where eight cannot be read).
TEST_CASE("Columns count characters across words of eight bytes", "[load][location]") {
  const std::string text =
      "  <Act name=\"Ballf\xC3\xBChrung \xE2\x86\x92 Tor\" angle=\"90\xC2\xB0\" "
      "x=\"\xF0\x9F\x98\x80\"/>\n"
      "\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9 abcdefghijklmnop \xE2\x86\x92\n"
      "tail \xC3\xA9";
  auto expected = [&](std::size_t offset) {
    int line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line, column = 1;
      } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
        ++column;
      }
    }
    return std::to_string(line) + ":" + std::to_string(column);
  };
  for (std::size_t stride : {std::size_t{1}, std::size_t{13}}) {
    TextPosition pos(text, "u.xml");
    for (std::size_t offset = 0; offset <= text.size(); offset += stride)
      REQUIRE(loc(pos.at(static_cast<std::ptrdiff_t>(offset))) == expected(offset));
    REQUIRE(loc(pos.at(static_cast<std::ptrdiff_t>(text.size()))) == expected(text.size()));
  }
}
