// SPDX-License-Identifier: GPL-3.0-or-later
// A take as one self-contained web page: the animated glb, the sound and the player (three.js),
// inlined, so that it plays from a file manager's double click with no network.
#include <cstdio>

#include "player_js.h"
#include "take_writers.h"
#include "toon/base/atomic_file.h"
#include "toon/speech/synthesizer.h"

namespace toon::app {
namespace {

// Base64 of the bytes, in 76-character lines where `lines` (else one).
std::string base64(std::string_view bytes, bool lines) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4 + bytes.size() / 57 + 1);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const auto b = [&](size_t k) {
      return k < bytes.size() ? static_cast<uint32_t>(static_cast<unsigned char>(bytes[k])) : 0u;
    };
    const uint32_t n = b(i) << 16 | b(i + 1) << 8 | b(i + 2);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
    if (lines && (i / 3 + 1) % 19 == 0) out += '\n';
  }
  return out;
}

// Text for an HTML element's content: & < > escaped.
std::string htmlText(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out += c;
    }
  }
  return out;
}

constexpr std::string_view kStyle =
    "html,body{margin:0;height:100%;background:#eef1f7;font-family:sans-serif}"
    "#stage{position:absolute;inset:0}#stage canvas{width:100%;height:100%;display:block}"
    "#play{position:absolute;left:50%;bottom:8%;transform:translateX(-50%);font-size:1.3em;"
    "padding:.5em 1.4em;border-radius:2em;border:2px solid #1c1c24;background:#fff;cursor:pointer}"
    "#play:disabled{opacity:.4}";

}  // namespace

base::Status writeHtml(const Take& take, const std::string& path, TakeResult& result) {
  if (!kPlayerBuilt) {
    return base::Error{path, 0, 0,
                       "this toonface was built without the web player: run 'npm ci' in "
                       "engine/web/page (tools/test does), then rebuild"};
  }
  base::Result<std::string> glb = takeGlbBytes(take, result.frames);
  if (!glb) return base::Error{path, 0, 0, glb.error().message};
  const std::string wav = take.sound != nullptr
                              ? audio::wavBytes(*take.sound)
                              : audio::wavBytes(audio::Pcm{speech::kSampleRate, 1, {}});
  const glm::vec3 bg = take.render.background;
  char meta[256];
  std::snprintf(meta, sizeof meta,
                "{\"fps\": %g, \"duration\": %.6f, \"frames\": %lld, \"background\": [%g, %g, %g]}",
                take.fps, take.duration, static_cast<long long>(result.frames),
                static_cast<double>(bg.r), static_cast<double>(bg.g), static_cast<double>(bg.b));
  std::string page =
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>toonface: " +
      htmlText(take.label) + "</title>\n<style>" + std::string(kStyle) +
      "</style>\n</head>\n<body>\n<div id=\"stage\"></div>\n"
      "<button id=\"play\" disabled>&#9654; Play</button>\n"
      "<audio id=\"toon-audio\" preload=\"auto\" src=\"data:audio/wav;base64," +
      base64(wav, false) + "\"></audio>\n<script id=\"toon-take\" type=\"application/json\">" +
      meta + "</script>\n<script id=\"toon-glb\" type=\"application/octet-stream\">\n" +
      base64(glb.value(), true) + "</script>\n<script>\n" + playerScript() +
      "\n</script>\n</body>\n</html>\n";
  return base::writeFileAtomic(path, page);
}

}  // namespace toon::app
