// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/line_input.h"

namespace toon::base {

LineRead readLineBounded(std::istream& in, std::string& line, size_t max_bytes) {
  line.clear();
  bool any = false, cut = false;
  for (int c = in.get(); c != std::istream::traits_type::eof(); c = in.get()) {
    any = true;
    if (c == '\n') break;
    if (line.size() < max_bytes) {
      line += static_cast<char>(c);
    } else {
      cut = true;
    }
  }
  if (!any) return LineRead::end;
  return cut ? LineRead::cut : LineRead::line;
}

}  // namespace toon::base
