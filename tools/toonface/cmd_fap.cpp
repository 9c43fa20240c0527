// toonface fap: info, check, convert and table.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <map>

#include "command.h"
#include "load_stream.h"
#include "scene_arg.h"
#include "toon/fap/fap_table.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface fap info FILE              frame rate, frames, duration, the FAPs used with their\n"
    "                                      range, and the visemes and expressions shown\n"
    "  toonface fap check FILE...          'FILE: ok' or the error for each; exit 1 if any failed\n"
    "  toonface fap convert IN OUT [--fps N] [--name NAME]\n"
    "                                      convert between .fap and .expr (one line per frame);\n"
    "                                      --fps sets the rate of frames read from .expr (25)\n"
    "  toonface fap table                  the 68 FAPs: number, name, unit, U/B, direction, "
    "group,\n"
    "                                      feature point\n"
    "\n"
    "Formats: .fap is the MPEG-4 ASCII FAP format (Xface and Greta dialects accepted); .expr "
    "holds\n"
    "expression lines, 68 integers per line. See docs/formats.md.\n";

void printError(const fap::Error& e) {
  std::fprintf(stderr, "%s\n", e.text().c_str());
}

int info(Args& args) {
  std::optional<std::string> path = args.shift();
  if (!args.finish()) return 2;
  if (!path) return usageError(args, "needs a FILE (see --help)");
  auto loaded = loadStream(*path);
  if (!loaded) {
    printError(loaded.error());
    return 1;
  }
  const fap::Stream& s = loaded.value();
  const bool is_fap = streamFormat(*path) == StreamFormat::fap;
  std::printf("file:      %s\n", path->c_str());
  if (is_fap) {
    std::printf("format:    MPEG-4 ASCII FAP, version %s, name %s\n", s.version.c_str(),
                s.name.c_str());
    std::printf("fps:       %g\n", s.fps);
  } else {
    std::printf("format:    expression lines (timed at %g fps)\n", s.fps);
  }
  std::printf("frames:    %zu\n", s.frames.size());
  std::printf("duration:  %.3f s\n", fap::duration(s));

  // A FAP is used where some frame sends it.
  struct Range {
    int32_t min = std::numeric_limits<int32_t>::max();
    int32_t max = std::numeric_limits<int32_t>::min();
    size_t frames = 0;
  };
  std::array<Range, fap::kFapCount> range{};
  std::array<size_t, fap::kVisemeCount> viseme_frames{};
  std::array<size_t, fap::kExpressionCount> expression_frames{};
  for (const fap::Frame& f : s.frames) {
    for (size_t i = 2; i < fap::kFapCount; ++i) {
      if (!f.mask[i]) continue;
      range[i].min = std::min(range[i].min, f.values[i]);
      range[i].max = std::max(range[i].max, f.values[i]);
      ++range[i].frames;
    }
    // Visemes and expressions count where they show with some weight.
    if (f.viseme.blend > 0) ++viseme_frames[f.viseme.select1];
    if (f.viseme.blend < fap::kBlendMax) ++viseme_frames[f.viseme.select2];
    if (f.expression.intensity1 > 0) ++expression_frames[f.expression.select1];
    if (f.expression.intensity2 > 0) ++expression_frames[f.expression.select2];
  }
  int used = 0;
  for (size_t i = 2; i < fap::kFapCount; ++i)
    used += range[i].frames > 0;
  std::printf("FAPs used: %d low-level\n", used);
  const auto table = fap::fapTable();
  for (size_t i = 2; i < fap::kFapCount; ++i) {
    if (range[i].frames == 0) continue;
    const fap::FapInfo& row = table[i];
    std::printf("  %2zu %-22.*s %-5.*s min %7d  max %7d  (sent in %zu frames)\n", i + 1,
                static_cast<int>(row.name.size()), row.name.data(),
                static_cast<int>(fap::fapuName(row.unit).size()), fap::fapuName(row.unit).data(),
                range[i].min, range[i].max, range[i].frames);
  }
  std::printf("visemes:  ");
  bool any = false;
  for (size_t v = 1; v < fap::kVisemeCount; ++v) {
    if (viseme_frames[v] == 0) continue;
    const auto name = fap::visemeTable()[v].name;
    std::printf(" %.*s (%zu frames)", static_cast<int>(name.size()), name.data(), viseme_frames[v]);
    any = true;
  }
  std::printf("%s\n", any ? "" : " none");
  std::printf("expressions:");
  any = false;
  for (size_t e = 1; e < fap::kExpressionCount; ++e) {
    if (expression_frames[e] == 0) continue;
    const auto name = fap::expressionTable()[e].name;
    std::printf(" %.*s (%zu frames)", static_cast<int>(name.size()), name.data(),
                expression_frames[e]);
    any = true;
  }
  std::printf("%s\n", any ? "" : " none");
  return 0;
}

int check(Args& args) {
  std::vector<std::string> paths = args.rest();
  if (!args.finish()) return 2;
  if (paths.empty()) return usageError(args, "needs at least one FILE (see --help)");
  int failed = 0;
  for (const std::string& path : paths) {
    auto loaded = loadStream(path);
    if (loaded) {
      std::printf("%s: ok (%zu frames)\n", path.c_str(), loaded.value().frames.size());
    } else {
      std::printf("%s\n", loaded.error().text().c_str());
      ++failed;
    }
  }
  return failed > 0 ? 1 : 0;
}

int convert(Args& args) {
  const std::optional<double> fps = fpsOption(args);
  std::optional<std::string> name = args.option("--name");
  std::optional<std::string> in = args.shift();
  std::optional<std::string> out = args.shift();
  if (!args.finish()) return 2;
  if (!fps) return usageError(args, "--fps must be a number above 0 and at most 1000");
  if (!in || !out) return usageError(args, "needs IN and OUT (see --help)");
  if (std::optional<std::string> extra = args.shift()) {
    return usageError(args, "takes one IN and one OUT; unexpected " + *extra);
  }
  if (streamFormat(*out) == StreamFormat::unknown) {
    return usageError(args, *out + ": unknown format: expected a .fap or .expr file");
  }
  auto loaded = loadStream(*in, *fps);
  if (!loaded) {
    printError(loaded.error());
    return 1;
  }
  fap::Stream& s = loaded.value();
  if (name) s.name = *name;
  if (fap::Status saved = saveStream(*out, s); !saved) {
    printError(saved.error());
    return 1;
  }
  std::printf("%s: %zu frames written\n", out->c_str(), s.frames.size());
  return 0;
}

int table(Args& args) {
  if (!args.finish()) return 2;
  std::printf("%-3s %-22s %-5s %-3s %-15s %-5s %-9s %s\n", "#", "name", "unit", "U/B", "positive",
              "group", "point", "description");
  for (const fap::FapInfo& row : fap::fapTable()) {
    const char* dir = row.direction == fap::Direction::unidirectional  ? "U"
                      : row.direction == fap::Direction::bidirectional ? "B"
                                                                       : "-";
    std::string point = row.point.group == 0 ? "-" : fap::featurePointName(row.point);
    if (row.point2.group != 0) point += "," + fap::featurePointName(row.point2);
    std::printf("%-3d %-22.*s %-5.*s %-3s %-15.*s %-5d %-9s %.*s\n", static_cast<int>(row.fap),
                static_cast<int>(row.name.size()), row.name.data(),
                static_cast<int>(fap::fapuName(row.unit).size()), fap::fapuName(row.unit).data(),
                dir, static_cast<int>(row.positive.size()), row.positive.data(), row.group,
                point.c_str(), static_cast<int>(row.description.size()), row.description.data());
  }
  return 0;
}

int run(Args& args) {
  return runVerb(args, {{"info", info}, {"check", check}, {"convert", convert}, {"table", table}},
                 kHelp);
}

}  // namespace

const Command& fapCommand() {
  static const Command c{
      "fap", "read, check and convert .fap streams and expression lines; FAP table", kHelp, run};
  return c;
}

}  // namespace toon::cli
