// toonface fap: info, check, convert and table.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <array>
#include <cstdio>

#include "command.h"
#include "scene_arg.h"
#include "toon/anim/fap_source.h"
#include "toon/base/json_string.h"
#include "toon/fap/fap_table.h"
#include "toon/fap/stream_stats.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface fap info FILE              frame rate, frames, duration, the FAPs used with their\n"
    "                                      range, and the visemes and expressions shown\n"
    "  toonface fap check FILE...          'FILE: ok' or the error for each; exit 1 if any failed\n"
    "  toonface fap convert IN OUT [--fps N] [--name NAME] [--to fap|expr]\n"
    "                                      convert between .fap and .expr (one line per frame);\n"
    "                                      --fps sets the rate of frames read from .expr (25);\n"
    "                                      - for IN reads standard input (its format from its\n"
    "                                      content), - for OUT writes standard output (the other\n"
    "                                      format, or --to)\n"
    "  toonface fap table                  the 68 FAPs: number, name, unit, U/B, direction, "
    "group,\n"
    "                                      feature point\n"
    "\n"
    "Formats: .fap is the MPEG-4 ASCII FAP format (Xface and Greta dialects accepted); .expr "
    "holds\n"
    "expression lines, 68 integers per line. See docs/formats.md. FILE may be - (standard input);\n"
    "--json prints info and check as JSON.\n";

void printError(const base::Error& e) {
  std::fprintf(stderr, "%s\n", e.text().c_str());
}

// The visemes or expressions (a table with .name) a stream shows, index 0 (sil, neutral) left out:
// " NAME (N frames)" each as text (" none" for none), or "NAME": N pairs as JSON.
template <size_t N, class Table>
void printShown(const std::array<size_t, N>& frames, const Table& table, bool json) {
  const char* sep = "";
  bool any = false;
  for (size_t i = 1; i < N; ++i) {
    if (frames[i] == 0) continue;
    const std::string_view name = table[i].name;
    if (json) {
      std::printf("%s%s: %zu", sep, base::jsonString(name).c_str(), frames[i]);
    } else {
      std::printf(" %.*s (%zu frames)", static_cast<int>(name.size()), name.data(), frames[i]);
    }
    sep = ", ";
    any = true;
  }
  if (!json && !any) std::printf(" none");
}

// fap info as text.
void printInfo(const std::string& path, const anim::FapStream& loaded, const fap::StreamStats& st) {
  const fap::Stream& s = loaded.stream;
  std::printf("file:      %s\n", path.c_str());
  if (loaded.format == anim::FapSourceFormat::fap) {
    std::printf("format:    MPEG-4 ASCII FAP, version %s, name %s\n", s.version.c_str(),
                s.name.c_str());
    std::printf("fps:       %g\n", s.fps);
  } else {
    std::printf("format:    expression lines (timed at %g fps)\n", s.fps);
  }
  std::printf("frames:    %zu\n", s.frames.size());
  std::printf("duration:  %.3f s\n", fap::duration(s));
  std::printf("FAPs used: %d low-level\n", st.low_level_used);
  const auto table = fap::fapTable();
  for (size_t i = 2; i < fap::kFapCount; ++i) {
    if (st.faps[i].frames == 0) continue;
    const fap::FapInfo& row = table[i];
    std::printf("  %2zu %-22.*s %-5.*s min %7d  max %7d  (sent in %zu frames)\n", i + 1,
                static_cast<int>(row.name.size()), row.name.data(),
                static_cast<int>(fap::fapuName(row.unit).size()), fap::fapuName(row.unit).data(),
                st.faps[i].min, st.faps[i].max, st.faps[i].frames);
  }
  std::printf("visemes:  ");
  printShown(st.viseme_frames, fap::visemeTable(), false);
  std::printf("\nexpressions:");
  printShown(st.expression_frames, fap::expressionTable(), false);
  std::printf("\n");
}

// fap info as one JSON object.
void printInfoJson(const std::string& path, const anim::FapStream& loaded,
                   const fap::StreamStats& st) {
  const fap::Stream& s = loaded.stream;
  const bool is_fap = loaded.format == anim::FapSourceFormat::fap;
  std::printf(
      "{\"file\": %s, \"format\": \"%s\", \"version\": %s, \"name\": %s, \"fps\": %g, "
      "\"frames\": %zu, \"duration\": %.3f,\n \"faps\": [",
      base::jsonString(path).c_str(), is_fap ? "fap" : "expr",
      base::jsonString(is_fap ? s.version : "").c_str(),
      base::jsonString(is_fap ? s.name : "").c_str(), s.fps, s.frames.size(), fap::duration(s));
  const auto table = fap::fapTable();
  const char* sep = "";
  for (size_t i = 2; i < fap::kFapCount; ++i) {
    if (st.faps[i].frames == 0) continue;
    std::printf(
        "%s\n  {\"fap\": %zu, \"name\": %s, \"unit\": %s, \"min\": %d, \"max\": %d, "
        "\"frames\": %zu}",
        sep, i + 1, base::jsonString(table[i].name).c_str(),
        base::jsonString(fap::fapuName(table[i].unit)).c_str(), st.faps[i].min, st.faps[i].max,
        st.faps[i].frames);
    sep = ",";
  }
  std::printf("],\n \"visemes\": {");
  printShown(st.viseme_frames, fap::visemeTable(), true);
  std::printf("},\n \"expressions\": {");
  printShown(st.expression_frames, fap::expressionTable(), true);
  std::printf("}}\n");
}

int info(Args& args) {
  std::optional<std::string> path = args.shift();
  if (!args.finish()) return 2;
  if (!path) return usageError(args, "needs a FILE, or - for standard input (see --help)");
  auto loaded = anim::readFapStream(*path);
  if (!loaded) {
    printError(loaded.error());
    return 1;
  }
  const fap::StreamStats stats = fap::streamStats(loaded.value().stream);
  if (globalOptions().json) {
    printInfoJson(*path, loaded.value(), stats);
  } else {
    printInfo(*path, loaded.value(), stats);
  }
  return 0;
}

int check(Args& args) {
  std::vector<std::string> paths = args.rest();
  if (!args.finish()) return 2;
  if (paths.empty()) return usageError(args, "needs at least one FILE (see --help)");
  int failed = 0;
  const bool json = globalOptions().json;
  if (json) std::printf("[");
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::string& path = paths[i];
    auto loaded = anim::readFapStream(path);
    if (json) {
      std::printf("%s\n {\"file\": %s, \"ok\": %s", i == 0 ? "" : ",",
                  base::jsonString(path).c_str(), loaded ? "true" : "false");
      if (loaded) {
        std::printf(", \"frames\": %zu}", loaded.value().stream.frames.size());
      } else {
        const base::Error& e = loaded.error();
        std::printf(", \"line\": %d, \"column\": %d, \"error\": %s}", e.line, e.column,
                    base::jsonString(e.message).c_str());
      }
    } else if (loaded) {
      std::printf("%s: ok (%zu frames)\n", path.c_str(), loaded.value().stream.frames.size());
    } else {
      std::printf("%s\n", loaded.error().text().c_str());
    }
    failed += loaded ? 0 : 1;
  }
  if (json) std::printf("\n]\n");
  return failed > 0 ? 1 : 0;
}

int convert(Args& args) {
  const std::optional<double> fps = fpsOption(args);
  std::optional<std::string> name = args.option("--name");
  std::optional<std::string> to = args.option("--to");
  std::optional<std::string> in = args.shift();
  std::optional<std::string> out = args.shift();
  if (!args.finish()) return 2;
  if (!in || !out) return usageError(args, "needs IN and OUT (see --help)");
  anim::FapSourceFormat out_format = anim::fapSourceFormat(*out);
  // An animation is read, never written: a stream has no keys to write.
  if (out_format == anim::FapSourceFormat::animation) out_format = anim::FapSourceFormat::unknown;
  if (to) {
    out_format = *to == "fap"    ? anim::FapSourceFormat::fap
                 : *to == "expr" ? anim::FapSourceFormat::expression_lines
                                 : anim::FapSourceFormat::unknown;
    if (out_format == anim::FapSourceFormat::unknown)
      return usageError(args, "--to must be fap or expr");
  }
  if (*out != "-" && out_format == anim::FapSourceFormat::unknown) {
    return usageError(args, *out + ": unknown format: expected a .fap or .expr file, or -");
  }
  auto loaded = anim::readFapStream(*in, *fps);
  if (!loaded) {
    printError(loaded.error());
    return 1;
  }
  // Standard output without --to takes the other format: a conversion changes it.
  if (out_format == anim::FapSourceFormat::unknown) {
    out_format = loaded.value().format == anim::FapSourceFormat::fap
                     ? anim::FapSourceFormat::expression_lines
                     : anim::FapSourceFormat::fap;
  }
  fap::Stream& s = loaded.value().stream;
  if (name) s.name = *name;
  if (base::Status saved = anim::writeFapStream(*out, out_format, s); !saved) {
    printError(saved.error());
    return 1;
  }
  if (*out != "-") std::printf("%s: %zu frames written\n", out->c_str(), s.frames.size());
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
