// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/talk/input.h"

#include <doctest/doctest.h>

#include <sstream>

#include "toon/base/line_input.h"

namespace toon::talk {

TEST_CASE("sanitizeInput: control characters and bad UTF-8 out, spaces collapsed, cut at a cap") {
  std::string notice;
  CHECK(sanitizeInput("  hello \t  there  ", notice) == "hello there");
  CHECK(notice.empty());
  CHECK(sanitizeInput("a\x01"
                      "b\xff"
                      "c",
                      notice) == "a b c");
  CHECK(notice == "characters that are not text were left out");
  CHECK(sanitizeInput("caf\xc3\xa9 au lait", notice, 4) == "caf");
  CHECK(notice == "the line was cut to its first 4 bytes");
}

TEST_CASE("printable: a reply cannot drive the terminal") {
  CHECK(printable("ok\x1b[31mred\x07") == "ok [31mred ");
  CHECK(printable("c1 \xc2\x9b"
                  "2J") == "c1  2J");
  CHECK(printable("caf\xc3\xa9") == "caf\xc3\xa9");
}

TEST_CASE("readLineBounded: an endless line is cut, the rest of it dropped") {
  std::istringstream in(std::string(100, 'x') + "\nshort\nlast");
  std::string line;
  CHECK(base::readLineBounded(in, line, 10) == base::LineRead::cut);
  CHECK(line == std::string(10, 'x'));
  CHECK(base::readLineBounded(in, line, 10) == base::LineRead::line);
  CHECK(line == "short");
  CHECK(base::readLineBounded(in, line, 10) == base::LineRead::line);
  CHECK(line == "last");
  CHECK(base::readLineBounded(in, line, 10) == base::LineRead::end);
  std::istringstream empty_line("\n");
  CHECK(base::readLineBounded(empty_line, line, 10) == base::LineRead::line);
  CHECK(line.empty());
}

}  // namespace toon::talk
