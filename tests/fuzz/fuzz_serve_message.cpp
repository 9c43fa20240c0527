// libFuzzer target for the serve protocol (engine/web/src/protocol.cpp): what the page sends (a
// line) and the binary messages the page decodes. Never crash; a refused line says why; what
// decodes encodes back to the same bytes.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "toon/web/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace toon;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::string error;
  const int opcode = size > 0 ? data[0] % 3 : 1;
  const auto line = web::acceptedLine(opcode, bytes, 500, error);
  if (!line && error.empty()) std::abort();
  if (line && (line->empty() || line->size() > 500)) std::abort();

  std::array<int32_t, fap::kFapCount> previous{};
  const auto d = web::decode({data, size}, previous, error);
  if (!d) {
    if (error.find("(byte ") == std::string::npos) std::abort();
    return 0;
  }
  std::vector<uint8_t> again;
  if (d->kind == web::Kind::audio) {
    web::appendAudio(again, d->turn, d->first, d->pcm);
  } else {
    std::array<int32_t, fap::kFapCount> sent{};
    web::appendFaps(again, d->turn, d->first, d->frames, sent);
  }
  // (a varint may be written longer than needed, and audio's second byte is 0: compare decoded)
  std::array<int32_t, fap::kFapCount> back{};
  const auto e = web::decode({again.data(), again.size()}, back, error);
  if (!e || e->frames != d->frames || e->pcm != d->pcm || e->first != d->first) std::abort();
  return 0;
}
