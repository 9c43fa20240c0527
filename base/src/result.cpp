// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/base/result.h"

namespace toon::base {

std::string Error::text() const {
  std::string out = file.empty() ? std::string() : file;
  if (!file.empty() && line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  if (!out.empty()) out += ": ";
  return out + message;
}

}  // namespace toon::base
