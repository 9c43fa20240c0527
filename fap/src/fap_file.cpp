// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/fap/fap_file.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "fap_parser.h"
#include "fast_scan.h"
#include "toon/base/atomic_file.h"
#include "toon/base/bounded_file.h"
#include "toon/base/float_chars.h"
#include "toon/base/text_reader.h"

namespace toon::fap {
namespace {

using base::text::LineSource;
using base::text::Tokens;

// Most tokens a value line can hold: frame number, FAP 1 (4), FAP 2 (6) and 66 low-level values.
constexpr int kMaxValueTokens = 1 + 4 + 6 + (kFapCount - 2);
// Frames a stream may hold: about 300 bytes each in memory (300 MB at the cap), over 11 hours at
// 25 fps. A header that declares more is refused before a frame is read.
constexpr int64_t kMaxFrames = kMaxStreamFrames;
// The first frame's number (later ones count up from it).
constexpr int64_t kMaxFrameNumber = 1'000'000'000;
constexpr double kMaxFps = 1000.0;

class FapParser {
 public:
  FapParser(LineSource& lines, bool fast) : lines_(lines), fast_(fast) {}

  base::Result<Stream> parse() {
    std::optional<std::string_view> line = nextDataLine();
    if (!line) return lines_.error() ? *lines_.error() : fail(1, 1, emptyMessage());
    if (auto err = parseHeader(*line)) return *err;
    // Room for the declared frames, but never more than the input can hold (each frame takes at
    // least a 135-byte mask line and a value line), so a lying header costs nothing.
    stream_.frames.reserve(static_cast<size_t>(
        std::min<int64_t>(declared_frames_, static_cast<int64_t>(lines_.sizeHint() / 137))));
    Frame held;
    for (;;) {
      line = nextDataLine();
      if (lines_.error()) return *lines_.error();
      if (!line) break;
      if (static_cast<int64_t>(stream_.frames.size()) == declared_frames_) {
        return fail(lines_.lineNumber(), 1,
                    "the header declares " + std::to_string(declared_frames_) +
                        " frames, but more follow (expected the end of the file)");
      }
      if (auto err = parseMask(*line, held)) return *err;
      const int mask_line = lines_.lineNumber();
      line = nextDataLine();
      if (lines_.error()) return *lines_.error();
      if (!line) {
        return fail(mask_line + 1, 1,
                    "the file ends after the mask line of frame " +
                        std::to_string(stream_.frames.size()) + "; expected its value line");
      }
      if (auto err = parseValues(*line, held)) return *err;
      stream_.frames.push_back(held);
    }
    if (static_cast<int64_t>(stream_.frames.size()) != declared_frames_) {
      return fail(lines_.lineNumber() + 1, 1,
                  "the file ends after " + std::to_string(stream_.frames.size()) +
                      " frames; the header declares " + std::to_string(declared_frames_));
    }
    return std::move(stream_);
  }

 private:
  base::Error fail(int line, int column, std::string message) const {
    return base::Error{lines_.file(), line, column, std::move(message)};
  }
  base::Error failHere(int column, std::string message) const {
    return fail(lines_.lineNumber(), column, std::move(message));
  }
  std::string emptyMessage() const {
    return "the file is empty; expected a header 'version name fps frames'";
  }

  std::optional<std::string_view> nextDataLine() {
    while (std::optional<std::string_view> line = lines_.next()) {
      if (!base::text::isEmptyOrComment(*line)) return line;
    }
    return std::nullopt;
  }

  // "version name fps frames". The name is free text (Greta writes "2.1 name with spaces 25 N"):
  // every word between the version and the last two fields, which are the rate and the count.
  std::optional<base::Error> parseHeader(std::string_view line) {
    static constexpr const char* kFields[] = {"a version number (e.g. 2.1)", "a stream name",
                                              "the frame rate", "the frame count"};
    Tokens tokens(line);
    std::vector<std::string_view> words;
    std::vector<int> column;
    for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next()) {
      words.push_back(t);
      column.push_back(tokens.column());
    }
    if (words.size() < 4) {
      return failHere(tokens.column(), std::string("header: expected ") + kFields[words.size()] +
                                           " (the header is 'version name fps frames')");
    }
    const size_t n = words.size();
    if (!base::text::parseNumber(words[0])) {
      return failHere(column[0], "header: expected a version number (e.g. 2.1), found " +
                                     base::text::quoted(words[0]));
    }
    const std::optional<double> fps = base::text::parseNumber(words[n - 2]);
    if (!fps || *fps <= 0.0 || *fps > kMaxFps) {
      return failHere(column[n - 2],
                      "header: expected a frame rate above 0 and at most 1000, found " +
                          base::text::quoted(words[n - 2]));
    }
    const std::optional<int64_t> frames = base::text::parseInteger(words[n - 1]);
    if (!frames || *frames < 0 || *frames > kMaxFrames) {
      return failHere(column[n - 1], "header: expected a frame count from 0 to " +
                                         std::to_string(kMaxFrames) + ", found " +
                                         base::text::quoted(words[n - 1]));
    }
    std::string name;
    for (size_t i = 1; i + 2 < n; ++i) {
      for (size_t k = 0; k < words[i].size(); ++k) {
        const auto c = static_cast<unsigned char>(words[i][k]);
        if (c < 0x20 || c == 0x7f) {
          return failHere(column[i] + static_cast<int>(k),
                          "header: the stream name holds a control character");
        }
      }
      if (i > 1) name += ' ';
      name += words[i];
    }
    stream_.version = std::string(words[0]);
    stream_.name = std::move(name);
    stream_.fps = *fps;
    declared_frames_ = *frames;
    return std::nullopt;
  }

  std::optional<base::Error> parseMask(std::string_view line, Frame& frame) {
    if (fast_ && detail::fastMask(line, frame.mask)) return std::nullopt;
    Tokens tokens(line);
    int count = 0;
    frame.mask.reset();
    for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next()) {
      if (t.size() != 1 || (t[0] != '0' && t[0] != '1')) {
        return failHere(tokens.column(), "mask of frame " + std::to_string(stream_.frames.size()) +
                                             ": expected 0 or 1, found " + base::text::quoted(t));
      }
      if (count == kFapCount + 1) {
        return failHere(tokens.column(), "mask of frame " + std::to_string(stream_.frames.size()) +
                                             ": expected 68 flags (or Greta's 69), found more");
      }
      // Greta writes a 69th flag; it stands for no FAP and is ignored.
      if (t[0] == '1' && count < kFapCount) frame.mask.set(static_cast<size_t>(count));
      ++count;
    }
    if (count < kFapCount) {
      return failHere(tokens.column(), "mask of frame " + std::to_string(stream_.frames.size()) +
                                           ": expected 68 flags, found " + std::to_string(count));
    }
    return std::nullopt;
  }

  // Reads a value line into the held frame. The fast scan handles well-formed lines; where it
  // meets anything else, or a check fails, the careful scan reads the line again and explains.
  std::optional<base::Error> parseValues(std::string_view line, Frame& frame) {
    if (fast_) {
      std::optional<base::Error> err = parseValuesWith(line, frame, true);
      if (!err || !retry_) return err;
      retry_ = false;
    }
    return parseValuesWith(line, frame, false);
  }

  std::optional<base::Error> parseValuesWith(std::string_view line, Frame& frame, bool fast) {
    const size_t frame_index = stream_.frames.size();
    std::array<int64_t, kMaxValueTokens> val;
    std::array<int, kMaxValueTokens> col{};
    int n = fast ? detail::fastIntegers(line, val.data(), kMaxValueTokens) : -1;
    int end_column = 0;
    if (n < 0) {
      if (fast) return retry();
      n = 0;
      Tokens tokens(line);
      for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next()) {
        if (n == kMaxValueTokens) {
          return failHere(tokens.column(), "values of frame " + std::to_string(frame_index) +
                                               ": too many values for its mask");
        }
        const std::optional<int64_t> v = base::text::parseInteger(t);
        if (!v) {
          return failHere(tokens.column(), "values of frame " + std::to_string(frame_index) +
                                               ": expected an integer, found " +
                                               base::text::quoted(t));
        }
        val[static_cast<size_t>(n)] = *v;
        col[static_cast<size_t>(n++)] = tokens.column();
      }
      end_column = tokens.column();
    }
    // Errors need columns, which only the careful scan knows.
    auto failAt = [&](int column, std::string message) -> std::optional<base::Error> {
      if (fast) return retry();
      return failHere(column, std::move(message));
    };

    // Frame numbers count up by one from the first frame's.
    if (n == 0) {
      return failAt(end_column,
                    "expected the frame number of frame " + std::to_string(frame_index));
    }
    const int64_t expected_number = stream_.first_frame + static_cast<int64_t>(frame_index);
    if (frame_index == 0) {
      if (val[0] < 0 || val[0] > kMaxFrameNumber) {
        return failAt(col[0], "expected a frame number from 0 to 1000000000, found " +
                                  std::to_string(val[0]));
      }
      stream_.first_frame = val[0];
    } else if (val[0] != expected_number) {
      return failAt(col[0], "expected frame number " + std::to_string(expected_number) +
                                " (frames count up by one), found " + std::to_string(val[0]));
    }

    // The layout of FAP 1 and FAP 2 follows from the count: 4 and 6 fields (standard) or one each
    // (Greta).
    const bool has_viseme = frame.mask[0];
    const bool has_expression = frame.mask[1];
    const int low = static_cast<int>(frame.mask.count()) - has_viseme - has_expression;
    int viseme_fields = has_viseme ? 4 : 0;
    int expression_fields = has_expression ? 6 : 0;
    const int got = n - 1;
    if (got != low + viseme_fields + expression_fields) {
      const int greta_v = has_viseme ? 1 : 0;
      const int greta_e = has_expression ? 1 : 0;
      bool matched = false;
      for (int v : {viseme_fields, greta_v}) {
        for (int e : {expression_fields, greta_e}) {
          if (!matched && got == low + v + e) {
            viseme_fields = v;
            expression_fields = e;
            matched = true;
          }
        }
      }
      if (!matched) {
        const int want = low + viseme_fields + expression_fields;
        const int column = got > want ? col[static_cast<size_t>(want + 1)] : end_column;
        return failAt(column, "values of frame " + std::to_string(frame_index) +
                                  ": the mask sends " + std::to_string(want) + " values, found " +
                                  std::to_string(got));
      }
    }

    int k = 1;
    auto field = [&](int64_t lo, int64_t hi, const char* what,
                     uint8_t& out) -> std::optional<base::Error> {
      const auto i = static_cast<size_t>(k++);
      if (val[i] < lo || val[i] > hi) {
        return failAt(col[i], std::string(what) + " must be " + std::to_string(lo) + ".." +
                                  std::to_string(hi) + ", found " + std::to_string(val[i]));
      }
      out = static_cast<uint8_t>(val[i]);
      return std::nullopt;
    };
    auto flag = [&](const char* what, bool& out) -> std::optional<base::Error> {
      uint8_t b = 0;
      if (auto err = field(0, 1, what, b)) return err;
      out = b != 0;
      return std::nullopt;
    };
    if (viseme_fields == 4) {
      VisemeFap v;
      if (auto e = field(0, kVisemeCount - 1, "viseme_select1", v.select1)) return e;
      if (auto e = field(0, kVisemeCount - 1, "viseme_select2", v.select2)) return e;
      if (auto e = field(0, kBlendMax, "viseme_blend", v.blend)) return e;
      if (auto e = flag("viseme_def", v.def)) return e;
      frame.viseme = v;
    } else if (viseme_fields == 1) {
      VisemeFap v;  // Greta: one viseme, shown alone
      if (auto e = field(0, kVisemeCount - 1, "viseme", v.select1)) return e;
      frame.viseme = v;
    }
    if (expression_fields == 6) {
      ExpressionFap x;
      if (auto e = field(0, kExpressionCount - 1, "expression_select1", x.select1)) return e;
      if (auto e = field(0, kIntensityMax, "expression_intensity1", x.intensity1)) return e;
      if (auto e = field(0, kExpressionCount - 1, "expression_select2", x.select2)) return e;
      if (auto e = field(0, kIntensityMax, "expression_intensity2", x.intensity2)) return e;
      if (auto e = flag("init_face", x.init_face)) return e;
      if (auto e = flag("expression_def", x.def)) return e;
      frame.expression = x;
    } else if (expression_fields == 1) {
      ExpressionFap x;  // Greta: one expression at full intensity
      if (auto e = field(0, kExpressionCount - 1, "expression", x.select1)) return e;
      x.intensity1 = x.select1 == 0 ? 0 : kIntensityMax;
      frame.expression = x;
    }
    const auto table = fapTable();
    for (size_t f = 2; f < kFapCount; ++f) {
      if (!frame.mask[f]) continue;
      const auto i = static_cast<size_t>(k++);
      const int32_t limit = table[f].limit;
      if (val[i] < -limit || val[i] > limit) {
        return failAt(col[i], std::string(table[f].name) + " (FAP " + std::to_string(f + 1) +
                                  ") must be within ±" + std::to_string(limit) + ", found " +
                                  std::to_string(val[i]));
      }
      frame.values[f] = static_cast<int32_t>(val[i]);
    }
    return std::nullopt;
  }

  std::optional<base::Error> retry() {
    retry_ = true;
    return base::Error{};
  }

  LineSource& lines_;
  bool fast_ = true;
  bool retry_ = false;
  Stream stream_;
  int64_t declared_frames_ = 0;
};

void appendInt(std::string& out, int64_t v) {
  char buf[24];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, p);
}

}  // namespace

base::Result<Stream> parseFap(std::string_view text, std::string_view file) {
  return detail::parseFapWith(text, file, true);
}

base::Result<Stream> detail::parseFapWith(std::string_view text, std::string_view file, bool fast) {
  LineSource lines(text, file);
  return FapParser(lines, fast).parse();
}

base::Result<Stream> readFap(const std::string& path) {
  // A folder or a FIFO is refused here, before a read could fail oddly or wait for a writer.
  auto f = base::openRegularFile(path);
  if (!f) return f.error();
  LineSource lines(f.value().get(), path);
  return FapParser(lines, true).parse();
}

std::string fapText(const Stream& stream) {
  std::string out;
  out.reserve(64 + stream.frames.size() * 400);
  // The version a number; the name words of printable characters, one space between them,
  // none starting with '#' (a comment): then the header reads back as it was written.
  const bool version_ok = base::text::parseNumber(stream.version).has_value();
  out += version_ok ? stream.version : std::string("2.1");
  out += ' ';
  std::string name;
  bool word_start = true;
  for (char c : stream.name) {
    if (base::text::isBlank(c) || c == '\n' || c == '\r') {
      word_start = true;
      continue;
    }
    if (word_start && !name.empty()) name += ' ';
    const auto u = static_cast<unsigned char>(c);
    name += (u < 0x20 || u == 0x7f || (word_start && c == '#')) ? '_' : c;
    word_start = false;
  }
  out += name.empty() ? std::string("toonface") : name;
  out += ' ';
  // Fixed notation: the reader takes no exponents, and the shortest fixed form reads back exactly.
  base::appendFixed(out, stream.fps);
  out += ' ';
  appendInt(out, static_cast<int64_t>(stream.frames.size()));
  out += '\n';
  int64_t number = stream.first_frame;
  for (const Frame& frame : stream.frames) {
    for (int i = 0; i < kFapCount; ++i) {
      if (i > 0) out += ' ';
      out += frame.mask[static_cast<size_t>(i)] ? '1' : '0';
    }
    out += '\n';
    appendInt(out, number++);
    auto put = [&](int64_t v) {
      out += ' ';
      appendInt(out, v);
    };
    if (frame.mask[0]) {
      put(frame.viseme.select1);
      put(frame.viseme.select2);
      put(frame.viseme.blend);
      put(frame.viseme.def);
    }
    if (frame.mask[1]) {
      put(frame.expression.select1);
      put(frame.expression.intensity1);
      put(frame.expression.select2);
      put(frame.expression.intensity2);
      put(frame.expression.init_face);
      put(frame.expression.def);
    }
    for (int i = 2; i < kFapCount; ++i) {
      if (frame.mask[static_cast<size_t>(i)]) put(frame.values[static_cast<size_t>(i)]);
    }
    out += '\n';
  }
  return out;
}

base::Status writeFap(const std::string& path, const Stream& stream) {
  return base::writeFileAtomic(path, fapText(stream));
}

}  // namespace toon::fap
