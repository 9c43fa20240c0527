// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/expr/curve_set.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "toon/base/bounded_file.h"
#include "toon/base/float_chars.h"
#include "toon/base/text_reader.h"

namespace toon::expr {
namespace {

namespace text = base::text;

constexpr int kMaxSamples = 4096;
constexpr int kMaxCurves = 1024;
constexpr double kMaxCoordinate = 1000.0;  // metres: a face is not a kilometre wide
// Each patch is a PDE solve over rows × samples, so their count and their sum bound the work a
// set can ask for (the generic templates: 8 patches, 32 × 33 in all).
constexpr int kMaxPatches = 64;
constexpr int64_t kMaxPatchGrid = 65'536;  // rows × samples, summed over the patches
constexpr int kMaxLandmarks = 1024;
constexpr size_t kMaxCurveSetBytes = size_t{16} << 20;

struct Reader {
  text::LineSource lines;
  std::string file;
  base::Error error(int column, const std::string& what) const {
    return base::Error{file, lines.lineNumber(), column, what};
  }
};

// The next token as an integer in lo..hi; `what` names it in the error.
base::Result<int> integer(const Reader& r, text::Tokens& t, const char* what, int lo, int hi) {
  const std::string_view tok = t.next();
  const std::optional<int64_t> v = text::parseInteger(tok);
  if (tok.empty() || !v || *v < lo || *v > hi) {
    return r.error(t.column(), std::string("expected ") + what + " (" + std::to_string(lo) + ".." +
                                   std::to_string(hi) + "), found " +
                                   (tok.empty() ? "the end of the line" : text::quoted(tok)));
  }
  return static_cast<int>(*v);
}

// Ok where the line has no more tokens.
base::Status endOfLine(const Reader& r, text::Tokens& t) {
  const std::string_view extra = t.next();
  if (!extra.empty()) return r.error(t.column(), "unexpected " + text::quoted(extra));
  return base::Ok{};
}

// A point line (its first coordinate `x`, the token `word` at `word_column`, already read): three
// coordinates appended to `current` (null: the line is not inside a curve).
base::Status readPoint(const Reader& r, text::Tokens& t, std::string_view word, int word_column,
                       double x, const CurveSet& set, Curve* current) {
  if (current == nullptr) return r.error(word_column, "a point outside any curve");
  if (static_cast<int>(current->points.size()) >= set.samples) {
    return r.error(word_column, "curve " + std::to_string(current->id) + " has more than " +
                                    std::to_string(set.samples) + " points");
  }
  if (std::abs(x) > kMaxCoordinate) {
    return r.error(word_column, "a coordinate beyond ±1000 m: " + text::quoted(word));
  }
  glm::dvec3 p{x, 0, 0};
  for (int k = 1; k < 3; ++k) {
    const std::string_view tok = t.next();
    const std::optional<double> v = text::parseNumber(tok);
    if (v && std::abs(*v) > kMaxCoordinate) {
      return r.error(t.column(), "a coordinate beyond ±1000 m: " + text::quoted(tok));
    }
    if (!v) {
      return r.error(t.column(), "expected a coordinate, found " +
                                     (tok.empty() ? "the end of the line" : text::quoted(tok)));
    }
    p[k] = *v;
  }
  if (auto s = endOfLine(r, t); !s) return s.error();
  current->points.push_back(p);
  return base::Ok{};
}

// The rest of a "curve ID open|closed [NAME]" line; `ids` holds the ids defined so far.
base::Result<Curve> readCurve(const Reader& r, text::Tokens& t, int word_column,
                              const CurveSet& set, std::set<int>& ids) {
  if (set.samples == 0) return r.error(word_column, "'samples' must come before the curves");
  if (static_cast<int>(set.curves.size()) >= kMaxCurves) {
    return r.error(word_column, "more than " + std::to_string(kMaxCurves) + " curves");
  }
  auto id = integer(r, t, "a curve id", 0, kMaxCurves - 1);
  if (!id) return id.error();
  if (!ids.insert(id.value()).second) {
    return r.error(t.column(), "curve " + std::to_string(id.value()) + " is defined twice");
  }
  const std::string_view kind = t.next();
  if (kind != "open" && kind != "closed") {
    return r.error(t.column(), "expected 'open' or 'closed', found " +
                                   (kind.empty() ? "the end of the line" : text::quoted(kind)));
  }
  Curve c;
  c.id = id.value();
  c.closed = kind == "closed";
  c.name = std::string(t.next());
  if (auto s = endOfLine(r, t); !s) return s.error();
  return c;
}

// The rest of a "patch NAME [region R] [a A] [rows N] curves C0 C1 C2 C3" line; `grid` (rows ×
// samples of the patches so far) grows by the patch's.
base::Result<Patch> readPatch(const Reader& r, text::Tokens& t, int word_column,
                              const CurveSet& set, int64_t& grid) {
  if (static_cast<int>(set.patches.size()) >= kMaxPatches) {
    return r.error(word_column, "more than " + std::to_string(kMaxPatches) + " patches");
  }
  Patch p;
  p.name = std::string(t.next());
  if (p.name.empty()) return r.error(t.column(), "expected the patch's name");
  bool have_curves = false;
  for (std::string_view key = t.next(); !key.empty(); key = t.next()) {
    if (key == "region") {
      p.region = std::string(t.next());
      if (p.region.empty()) return r.error(t.column(), "expected a region name");
    } else if (key == "a") {
      const std::string_view tok = t.next();
      const std::optional<double> a = text::parseNumber(tok);
      if (!a || !(*a > 0.0) || *a > 10.0) {
        return r.error(t.column(), "expected a in (0, 10], found " + text::quoted(tok));
      }
      p.a = *a;
    } else if (key == "rows") {
      auto rows = integer(r, t, "rows", 1, 256);
      if (!rows) return rows.error();
      p.rows = rows.value();
    } else if (key == "curves") {
      for (int k = 0; k < 4; ++k) {
        auto id = integer(r, t, "a curve id", 0, kMaxCurves - 1);
        if (!id) return id.error();
        const int column = t.column();
        const Curve* c = set.curve(id.value());
        if (c == nullptr) {
          return r.error(column, "curve " + std::to_string(id.value()) + " is not defined");
        }
        if (k > 0 && c->closed != set.curve(p.curves[0])->closed) {
          return r.error(column, "a patch's curves must be all open or all closed");
        }
        p.curves[static_cast<size_t>(k)] = id.value();
      }
      have_curves = true;
    } else {
      return r.error(t.column(), "expected region, a, rows or curves, found " + text::quoted(key));
    }
  }
  if (!have_curves) return r.error(word_column, "the patch names no curves");
  grid += static_cast<int64_t>(p.rows) * set.samples;
  if (grid > kMaxPatchGrid) {
    return r.error(word_column, "the patches' rows × samples add up to more than " +
                                    std::to_string(kMaxPatchGrid));
  }
  if (p.region.empty()) p.region = p.name;
  return p;
}

// The rest of a "landmark POINT curve ID sample J" line.
base::Result<Landmark> readLandmark(const Reader& r, text::Tokens& t, int word_column,
                                    const CurveSet& set) {
  if (static_cast<int>(set.landmarks.size()) >= kMaxLandmarks) {
    return r.error(word_column, "more than " + std::to_string(kMaxLandmarks) + " landmarks");
  }
  const std::string_view name = t.next();
  const std::optional<fap::FeaturePointId> fp = fap::featurePointByName(name);
  if (!fp)
    return r.error(t.column(), "expected a feature point (2.1 …), found " + text::quoted(name));
  if (t.next() != "curve") return r.error(t.column(), "expected 'curve'");
  auto id = integer(r, t, "a curve id", 0, kMaxCurves - 1);
  if (!id) return id.error();
  if (set.curve(id.value()) == nullptr) {
    return r.error(t.column(), "curve " + std::to_string(id.value()) + " is not defined");
  }
  if (t.next() != "sample") return r.error(t.column(), "expected 'sample'");
  auto j = integer(r, t, "a sample number", 0, set.samples - 1);
  if (!j) return j.error();
  if (auto s = endOfLine(r, t); !s) return s.error();
  return Landmark{*fp, id.value(), j.value()};
}

}  // namespace

const Curve* CurveSet::curve(int id) const {
  for (const Curve& c : curves) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

base::Result<CurveSet> parseCurveSet(std::string_view input, std::string_view file) {
  Reader r{text::LineSource(input, file), std::string(file)};
  CurveSet set;
  bool have_header = false;
  Curve* current = nullptr;
  std::set<int> ids;
  int64_t grid = 0;  // rows × samples of the patches so far
  while (std::optional<std::string_view> line = r.lines.next()) {
    if (text::isEmptyOrComment(*line)) continue;
    text::Tokens t(*line);
    const std::string_view word = t.next();
    const int word_column = t.column();
    if (!have_header) {
      if (word != "toonface-curves") {
        return r.error(word_column, "expected the header 'toonface-curves 1'");
      }
      auto version = integer(r, t, "the format version", 1, 1);
      if (!version) return version.error();
      if (auto s = endOfLine(r, t); !s) return s.error();
      have_header = true;
      continue;
    }
    // A point line: three numbers, inside a curve.
    if (const std::optional<double> x = text::parseNumber(word)) {
      if (auto s = readPoint(r, t, word, word_column, *x, set, current); !s) return s.error();
      continue;
    }
    if (current != nullptr && static_cast<int>(current->points.size()) != set.samples) {
      return r.error(word_column, "curve " + std::to_string(current->id) + " has " +
                                      std::to_string(current->points.size()) + " points, not " +
                                      std::to_string(set.samples));
    }
    current = nullptr;
    if (word == "expression") {
      const std::string_view name = t.next();
      if (name.empty()) return r.error(t.column(), "expected the expression's name");
      set.expression = std::string(name);
      if (auto s = endOfLine(r, t); !s) return s.error();
    } else if (word == "samples") {
      if (set.samples != 0) return r.error(word_column, "a second 'samples' line");
      auto m = integer(r, t, "the samples per curve", 4, kMaxSamples);
      if (!m) return m.error();
      set.samples = m.value();
      if (auto s = endOfLine(r, t); !s) return s.error();
    } else if (word == "curve") {
      auto c = readCurve(r, t, word_column, set, ids);
      if (!c) return c.error();
      set.curves.push_back(std::move(c.value()));
      current = &set.curves.back();
    } else if (word == "patch") {
      auto p = readPatch(r, t, word_column, set, grid);
      if (!p) return p.error();
      set.patches.push_back(std::move(p.value()));
    } else if (word == "landmark") {
      auto l = readLandmark(r, t, word_column, set);
      if (!l) return l.error();
      set.landmarks.push_back(l.value());
    } else {
      return r.error(word_column,
                     "expected expression, samples, curve, patch, landmark or a point, found " +
                         text::quoted(word));
    }
  }
  if (r.lines.error()) return *r.lines.error();
  if (current != nullptr && static_cast<int>(current->points.size()) != set.samples) {
    return r.error(1, "curve " + std::to_string(current->id) + " has " +
                          std::to_string(current->points.size()) + " points, not " +
                          std::to_string(set.samples));
  }
  if (!have_header)
    return base::Error{r.file, 1, 1, "empty: expected the header 'toonface-curves 1'"};
  if (set.patches.empty()) return r.error(1, "no patches");
  return set;
}

base::Result<CurveSet> readCurveSet(const std::string& path) {
  const base::Result<std::string> text = base::readFileBounded(path, kMaxCurveSetBytes);
  if (!text) return text.error();
  return parseCurveSet(text.value(), path);
}

std::string curveSetText(const CurveSet& set) {
  std::string out = "toonface-curves 1\n";
  if (!set.expression.empty()) out += "expression " + set.expression + "\n";
  out += "samples " + std::to_string(set.samples) + "\n";
  char buf[96];
  for (const Curve& c : set.curves) {
    out += "curve " + std::to_string(c.id) + (c.closed ? " closed" : " open");
    if (!c.name.empty()) out += " " + c.name;
    out += "\n";
    for (const glm::dvec3& p : c.points) {
      // Fixed notation, which the reader takes; a double's widest is 309 digits and the decimals.
      char point[3 * 330 + 8];
      std::snprintf(point, sizeof point, "  %.9f %.9f %.9f\n", p.x, p.y, p.z);
      out += point;
    }
  }
  for (const Patch& p : set.patches) {
    // a in the shortest fixed notation that reads back as the same double: a layout value, so
    // the same set must come back
    out += "patch " + p.name + " region " + p.region + " a ";
    base::appendFixed(out, p.a);
    std::snprintf(buf, sizeof buf, " rows %d curves %d %d %d %d\n", p.rows, p.curves[0],
                  p.curves[1], p.curves[2], p.curves[3]);
    out += buf;
  }
  for (const Landmark& l : set.landmarks) {
    out += "landmark " + fap::featurePointName(l.point) + " curve " + std::to_string(l.curve) +
           " sample " + std::to_string(l.sample) + "\n";
  }
  return out;
}

bool sameLayout(const CurveSet& a, const CurveSet& b) {
  if (a.samples != b.samples || a.patches != b.patches || a.landmarks != b.landmarks ||
      a.curves.size() != b.curves.size())
    return false;
  for (size_t i = 0; i < a.curves.size(); ++i) {
    if (a.curves[i].id != b.curves[i].id || a.curves[i].closed != b.curves[i].closed) return false;
  }
  return true;
}

}  // namespace toon::expr
