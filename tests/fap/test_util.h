// Helpers shared by the fap suites.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "toon/base/result.h"

namespace toon::test {

inline std::string samplePath(const std::string& name) {
  return std::string(TOON_SHARED_DIR) + "/mpeg4-samples/" + name;
}

inline std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "cannot open " << path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Checks that a result failed at line:column with a message containing `fragment`.
template <class R>
void checkError(const R& result, int line, int column, const std::string& fragment) {
  REQUIRE_FALSE(result.ok());
  const base::Error& e = result.error();
  INFO(e.text());
  CHECK(e.line == line);
  CHECK(e.column == column);
  CHECK(e.message.find(fragment) != std::string::npos);
  CHECK(e.text().find('\n') == std::string::npos);
}

}  // namespace toon::test
