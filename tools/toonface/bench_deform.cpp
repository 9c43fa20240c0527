// toonface bench deform: ns per vertex per frame for each bundled face, beside a dense
// blendshape product with Eigen and a plain copy of the same bytes, measured in the same run.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <Eigen/Dense>
#include <cstdio>
#include <cstring>
#include <random>

#include "bench.h"
#include "data_dir.h"
#include "toon/face/deform.h"
#include "toon/face/gltf_io.h"

namespace toon::cli {

int benchDeform(Args& args) {
  const std::optional<int64_t> frames_opt = args.integer("--frames", 1, 1000000, 300);
  std::vector<std::string> faces;
  while (std::optional<std::string> f = args.option("--face"))
    faces.push_back(facePathOf(*f));
  if (!args.finish()) return 2;
  const int frames = static_cast<int>(*frames_opt);
  if (faces.empty()) faces = bundledFacePaths();

  BenchReport report("deform");
  report.line(
      "bench deform: %d frames of random FAP values, best of 5 runs, ns per vertex per frame\n",
      frames);
  report.line("  %-8s %8s %10s %10s %10s %10s %9s %9s\n", "face", "vertices", "deform", "+normals",
              "blendshape", "copy", "vs blend", "vs copy");
  for (const std::string& path : faces) {
    auto face = face::loadFace(path);
    if (!face) {
      std::fprintf(stderr, "%s\n", face.error().text().c_str());
      return 1;
    }
    auto rig_or = face::buildRig(face.value());
    if (!rig_or) {
      std::fprintf(stderr, "%s\n", rig_or.error().text().c_str());
      return 1;
    }
    const face::Rig& rig = rig_or.value();
    size_t vertices = 0;
    for (const auto& o : rig.objects)
      vertices += o.rest.size();

    std::mt19937 rng(5);
    std::vector<fap::Frame> sequence(static_cast<size_t>(frames));
    for (fap::Frame& f : sequence) {
      for (size_t i = 2; i < fap::kFapCount; ++i) {
        const bool angle = fap::fapTable()[i].unit == fap::Fapu::au;
        f.values[i] =
            std::uniform_int_distribution<int>(angle ? -20000 : -400, angle ? 20000 : 400)(rng);
      }
    }
    face::Pose pose = face::restPose(rig);
    const double positions = bestSeconds(5, [&] {
      for (const fap::Frame& f : sequence)
        face::deform(rig, f, pose, false);
      keep(pose);
    });
    const double with_normals = bestSeconds(5, [&] {
      for (const fap::Frame& f : sequence)
        face::deform(rig, f, pose, true);
      keep(pose);
    });

    // What most engines do instead: one morph target per low-level FAP (66), the whole mesh
    // evaluated as a dense (3V × 66) matrix times the 66 weights. Targets made from our own rig,
    // one FAP at value 1 each, so the work is the same mesh's.
    Eigen::MatrixXf targets(static_cast<Eigen::Index>(3 * vertices), 66);
    Eigen::VectorXf rest(static_cast<Eigen::Index>(3 * vertices));
    {
      Eigen::Index k = 0;
      for (const auto& o : rig.objects) {
        for (const glm::vec3& p : o.rest) {
          rest.segment<3>(k) << p.x, p.y, p.z;
          k += 3;
        }
      }
      for (int t = 0; t < 66; ++t) {
        fap::Frame f;
        f.values[static_cast<size_t>(t + 2)] = 1;
        face::Pose one = face::restPose(rig);
        face::deform(rig, f, one, false);
        Eigen::Index r = 0;
        for (size_t o = 0; o < rig.objects.size(); ++o) {
          for (size_t i = 0; i < one.positions[o].size(); ++i, r += 3) {
            const glm::vec3 d = one.positions[o][i] - rig.objects[o].rest[i];
            targets(r, t) = d.x;
            targets(r + 1, t) = d.y;
            targets(r + 2, t) = d.z;
          }
        }
      }
    }
    Eigen::VectorXf weights(66);
    Eigen::VectorXf out(static_cast<Eigen::Index>(3 * vertices));
    const double blend = bestSeconds(5, [&] {
      for (const fap::Frame& f : sequence) {
        for (int t = 0; t < 66; ++t)
          weights[t] = static_cast<float>(f.values[static_cast<size_t>(t + 2)]);
        out.noalias() = rest + targets * weights;
        keep(out);
      }
    });
    // The memory-bandwidth bound: the same output bytes copied from the rest positions.
    std::vector<float> src(3 * vertices, 1.0f), dst(3 * vertices);
    const double copy = bestSeconds(5, [&] {
      for (int k = 0; k < frames; ++k) {
        std::memcpy(dst.data(), src.data(), src.size() * sizeof(float));
        keep(dst);
      }
    });
    auto ns = [&](double s) {
      return s * 1e9 / static_cast<double>(frames) / static_cast<double>(vertices);
    };
    const size_t slash = path.find_last_of('/');
    const std::string name = path.substr(slash == std::string::npos ? 0 : slash + 1);
    report.figure(figureKey(name + " vertices"), static_cast<double>(vertices));
    report.figure(figureKey(name + " deform ns per vertex"), ns(positions));
    report.figure(figureKey(name + " with normals ns per vertex"), ns(with_normals));
    report.figure(figureKey(name + " blendshape ns per vertex"), ns(blend));
    report.figure(figureKey(name + " copy ns per vertex"), ns(copy));
    report.figure(figureKey(name + " vs blend"), blend / positions);
    report.figure(figureKey(name + " vs copy"), positions / copy);
    report.line("  %-8s %8zu %10.3f %10.3f %10.3f %10.3f %8.1fx %8.2fx\n", name.c_str(), vertices,
                ns(positions), ns(with_normals), ns(blend), ns(copy), blend / positions,
                positions / copy);
  }
  report.line(
      "  vs blend: dense blendshapes' time / deform's (goal >= 10); vs copy: deform's time / the "
      "copy's"
      " (goal <= 3)\n");
  return 0;
}

}  // namespace toon::cli
