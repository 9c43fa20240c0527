// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/anim/animation.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>

#include "toon/base/atomic_file.h"
#include "toon/base/bounded_file.h"
#include "toon/base/float_chars.h"
#include "toon/base/text_reader.h"

namespace toon::anim {
namespace {

// The tangent at key i of one channel (Fritsch–Butland): zero at a turn, else a weighted harmonic
// mean of the slopes beside it, which keeps every piece monotone between its keys.
// `t` and `v` hold n keys.
double tangent(const double* t, const double* v, size_t n, size_t i) {
  if (n < 2) return 0.0;
  auto slope = [&](size_t k) { return (v[k + 1] - v[k]) / (t[k + 1] - t[k]); };
  if (i == 0) return slope(0);
  if (i == n - 1) return slope(n - 2);
  const double d0 = slope(i - 1), d1 = slope(i);
  if (d0 == 0.0 || d1 == 0.0 || (d0 > 0) != (d1 > 0)) return 0.0;
  const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
  return 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
}

int32_t rounded(double v) {
  return static_cast<int32_t>(std::lround(v));
}

// Frame a with its low-level values moved a fraction s (0..1) of the way to frame b's, rounded:
// how a stream's frames and a timed track's are interpolated.
fap::Frame between(const fap::Frame& a, const fap::Frame& b, double s) {
  fap::Frame out = a;
  for (size_t f = 2; f < fap::kFapCount; ++f) {
    out.values[f] = rounded(a.values[f] + s * (static_cast<double>(b.values[f]) - a.values[f]));
  }
  return out;
}

}  // namespace

fap::Frame sample(const Animation& a, double seconds) {
  if (a.keys.empty()) return fap::Frame{};
  const double u = a.duration > 0 ? std::clamp(seconds / a.duration, 0.0, 1.0) : 0.0;
  if (u <= a.keys.front().t) return a.keys.front().frame;
  if (u >= a.keys.back().t) return a.keys.back().frame;
  // keys[i].t <= u < keys[i + 1].t
  const auto next = std::upper_bound(a.keys.begin(), a.keys.end(), u,
                                     [](double x, const Key& k) { return x < k.t; });
  const size_t i = static_cast<size_t>(next - a.keys.begin()) - 1;
  const Key& k0 = a.keys[i];
  const Key& k1 = a.keys[i + 1];
  const double h = k1.t - k0.t;
  const double s = (u - k0.t) / h;
  fap::Frame out = k0.frame;
  out.mask = k0.frame.mask | k1.frame.mask;
  if (a.interpolation == Interpolation::linear || a.keys.size() < 2) {
    for (size_t f = 2; f < fap::kFapCount; ++f) {
      const double v0 = k0.frame.values[f], v1 = k1.frame.values[f];
      out.values[f] = rounded(v0 + s * (v1 - v0));
    }
    return out;
  }
  // Cubic Hermite with monotone tangents, channel by channel, from the keys around the interval.
  const size_t first = i > 0 ? i - 1 : i;
  const size_t last = std::min(a.keys.size() - 1, i + 2);
  const size_t n = last - first + 1;  // at most four keys
  std::array<double, 4> t{}, v{};
  for (size_t k = first; k <= last; ++k)
    t[k - first] = a.keys[k].t;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  for (size_t f = 2; f < fap::kFapCount; ++f) {
    for (size_t k = first; k <= last; ++k)
      v[k - first] = a.keys[k].frame.values[f];
    const double m0 = tangent(t.data(), v.data(), n, i - first),
                 m1 = tangent(t.data(), v.data(), n, i + 1 - first);
    const double y = h00 * v[i - first] + h10 * h * m0 + h01 * v[i + 1 - first] + h11 * h * m1;
    // Rounding can step one unit past a key; the keys' range is the promise.
    const double lo = std::min(v[i - first], v[i + 1 - first]),
                 hi = std::max(v[i - first], v[i + 1 - first]);
    out.values[f] = rounded(std::clamp(y, lo, hi));
  }
  return out;
}

fap::Frame sample(const fap::Stream& stream, double seconds) {
  if (stream.frames.empty()) return fap::Frame{};
  const double x = std::max(0.0, seconds) * stream.fps;
  const auto k = static_cast<size_t>(std::floor(x));
  if (k + 1 >= stream.frames.size()) return stream.frames.back();
  return between(stream.frames[k], stream.frames[k + 1], x - static_cast<double>(k));
}

fap::Frame sample(const TimedTrack& track, double seconds) {
  if (track.frames.empty()) return fap::Frame{};
  // times[k] <= seconds < times[k + 1]
  const auto next = std::upper_bound(track.times.begin(), track.times.end(), seconds);
  if (next == track.times.begin()) return track.frames.front();
  if (next == track.times.end()) return track.frames.back();
  const auto k = static_cast<size_t>(next - track.times.begin()) - 1;
  const double s = (seconds - track.times[k]) / (track.times[k + 1] - track.times[k]);
  return between(track.frames[k], track.frames[k + 1], s);
}

bool append(TimedTrack& track, double seconds, const fap::Frame& sent) {
  if (!std::isfinite(seconds) || (!track.times.empty() && seconds < track.times.back()))
    return false;
  fap::Frame frame = track.frames.empty() ? fap::Frame{} : track.frames.back();
  frame.mask = sent.mask;
  for (size_t f = 0; f < fap::kFapCount; ++f) {
    if (sent.mask[f]) frame.values[f] = sent.values[f];
  }
  if (sent.mask[0]) frame.viseme = sent.viseme;
  if (sent.mask[1]) frame.expression = sent.expression;
  track.times.push_back(seconds);
  track.frames.push_back(frame);
  return true;
}

void dropBefore(TimedTrack& track, double seconds) {
  const auto next = std::upper_bound(track.times.begin(), track.times.end(), seconds);
  if (next == track.times.begin()) return;
  const auto keep = static_cast<size_t>(next - track.times.begin()) - 1;  // the last at or before
  const auto drop = static_cast<std::ptrdiff_t>(keep);
  track.times.erase(track.times.begin(), track.times.begin() + drop);
  track.frames.erase(track.frames.begin(), track.frames.begin() + drop);
}

namespace {

// Beyond these an .anim is not an animation but junk or an attack (docs/formats.md).
constexpr double kMaxDurationSeconds = 3600.0;
constexpr size_t kMaxKeys = 10'000;
constexpr size_t kMaxExpressionFiles = 256;
constexpr size_t kMaxAnimBytes = size_t{16} << 20;
constexpr size_t kMaxExpressionFileBytes = size_t{4} << 20;
constexpr size_t kMaxExpressionBytesTotal = size_t{64} << 20;

struct Token {
  std::string_view text;
  int column;
};

std::vector<Token> tokens(std::string_view line) {
  std::vector<Token> out;
  base::text::Tokens t(line);
  for (std::string_view w = t.next(); !w.empty(); w = t.next())
    out.push_back({w, t.column()});
  return out;
}

}  // namespace

base::Result<Animation> parseAnimation(std::string_view text, std::string_view file,
                                       const ExpressionResolver& resolve) {
  Animation a;
  bool has_duration = false;
  // Each file is read once, however many keys name it.
  std::map<std::string, base::Result<std::vector<fap::ExpressionLine>>> files;
  base::text::LineSource reader(text, file);
  auto fail = [&](int column, std::string message) {
    return base::Error{std::string(file), reader.lineNumber(), column, std::move(message)};
  };
  while (const std::optional<std::string_view> next = reader.next()) {
    const std::string_view line = *next;
    const std::vector<Token> tok = tokens(line);
    if (tok.empty()) continue;
    const std::string_view word = tok[0].text;
    if (word == "duration") {
      if (tok.size() != 2) return fail(tok[0].column, "expected 'duration SECONDS'");
      const std::optional<double> d = base::text::parseNumber(tok[1].text);
      if (!d || *d <= 0)
        return fail(tok[1].column, "expected a duration in seconds above 0, found " +
                                       base::text::quoted(tok[1].text));
      if (*d > kMaxDurationSeconds) {
        return fail(tok[1].column, "a duration of " + base::text::quoted(tok[1].text) +
                                       " seconds; at most 3600 (an hour) are played");
      }
      a.duration = *d;
      has_duration = true;
    } else if (word == "interpolation") {
      if (tok.size() != 2 || (tok[1].text != "linear" && tok[1].text != "smooth")) {
        return fail(tok.size() > 1 ? tok[1].column : tok[0].column,
                    "expected 'interpolation linear' or 'interpolation smooth'");
      }
      a.interpolation = tok[1].text == "smooth" ? Interpolation::smooth : Interpolation::linear;
    } else if (word == "key") {
      if (tok.size() < 3)
        return fail(tok[0].column, "expected 'key T FILE[#LABEL]' or 'key T = 68 values'");
      const std::optional<double> t = base::text::parseNumber(tok[1].text);
      if (!t || *t < 0 || *t > 1)
        return fail(tok[1].column, "expected a fractional time from 0 to 1, found " +
                                       base::text::quoted(tok[1].text));
      if (!a.keys.empty() && *t <= a.keys.back().t) {
        return fail(tok[1].column, "key times must increase: " + std::string(tok[1].text) +
                                       " after " + std::to_string(a.keys.back().t));
      }
      if (a.keys.size() >= kMaxKeys)
        return fail(tok[0].column, "more than " + std::to_string(kMaxKeys) + " keys");
      Key key;
      key.t = *t;
      if (tok[2].text == "=") {
        // Inline: the 68 values of an expression line, text after '=' parsed as one.
        const size_t at = line.find('=') + 1;
        auto parsed = fap::parseExpressionLines(line.substr(at), file);
        if (!parsed) {
          const base::Error& e = parsed.error();
          return fail(e.column + static_cast<int>(at), e.message);
        }
        if (parsed.value().size() != 1) return fail(tok[2].column, "expected 68 values after '='");
        key.frame = parsed.value()[0].frame;
      } else {
        if (tok.size() != 3)
          return fail(tok[3].column, "expected the end of the line after the file name");
        const auto [path, label] = fap::parseExpressionRef(tok[2].text);
        auto found = files.find(path);
        if (found == files.end()) {
          if (files.size() >= kMaxExpressionFiles) {
            return fail(tok[2].column, "names more than " + std::to_string(kMaxExpressionFiles) +
                                           " expression files");
          }
          found = files.emplace(path, resolve(path)).first;
        }
        const auto& lines = found->second;
        if (!lines) return fail(tok[2].column, "cannot read " + path + ": " + lines.error().text());
        const fap::ExpressionLine* chosen = fap::findExpression(lines.value(), label);
        if (chosen == nullptr) {
          return fail(tok[2].column, label.empty()
                                         ? path + " holds no expression"
                                         : path + " has no line labelled '" + label + "'");
        }
        key.frame = chosen->frame;
        key.source = std::string(tok[2].text);
      }
      a.keys.push_back(std::move(key));
    } else {
      return fail(tok[0].column,
                  "expected duration, interpolation or key, found " + base::text::quoted(word));
    }
  }
  if (reader.error()) return *reader.error();
  if (!has_duration)
    return base::Error{std::string(file), 1, 1, "the animation has no 'duration SECONDS' line"};
  if (a.keys.empty()) return base::Error{std::string(file), 1, 1, "the animation has no keys"};
  return a;
}

base::Result<Animation> readAnimation(const std::string& path) {
  const base::Result<std::string> text = base::readFileBounded(path, kMaxAnimBytes);
  if (!text) return text.error();
  const std::string folder = base::folderOf(path);
  size_t budget = kMaxExpressionBytesTotal;
  return parseAnimation(
      text.value(), path,
      [&](const std::string& name) -> base::Result<std::vector<fap::ExpressionLine>> {
        // Only regular files in the .anim's folder; nothing else is opened, so
        // no error can show what a file outside holds.
        const base::Result<std::string> at = base::resolveInside(folder, name);
        if (!at) return base::plainError(at.error().message);
        const std::string shown = folder.empty() ? name : folder + "/" + name;
        const base::Result<std::string> bytes =
            base::readFileBounded(at.value(), std::min(kMaxExpressionFileBytes, budget));
        if (!bytes) {
          return base::Error{
              "", 0, 0,
              bytes.error().message +
                  (budget < kMaxExpressionFileBytes ? " (all the files it names together)" : "")};
        }
        budget -= bytes.value().size();
        return fap::parseExpressionLines(bytes.value(), shown);
      });
}

std::string animationText(const Animation& a) {
  // Fixed notation, which the reader takes and which reads back exactly.
  auto num = [](double v) {
    std::string text;
    base::appendFixed(text, v);
    return text;
  };
  std::string out = "# toonface animation (docs/animation.md)\n";
  out += "duration " + num(a.duration) + "\n";
  out += std::string("interpolation ") +
         (a.interpolation == Interpolation::smooth ? "smooth" : "linear") + "\n";
  for (const Key& k : a.keys) {
    out += "key " + num(k.t) + " ";
    if (!k.source.empty()) {
      out += k.source + "\n";
    } else {
      std::string line = fap::expressionLinesText({fap::ExpressionLine{k.frame, ""}});
      out += "= " + line;
    }
  }
  return out;
}

base::Status writeAnimation(const std::string& path, const Animation& a) {
  return base::writeFileAtomic(path, animationText(a));
}

}  // namespace toon::anim
