// facegen: makes the bundled cartoon faces from parameters, deterministically.
//   facegen OUT_DIR                     writes OUT_DIR/pip.glb, olli.glb and bo.glb
//   facegen --check DIR                 exit 1 unless DIR holds what facegen makes
// The same build gives the same bytes: a test regenerates the faces and compares them with the
// committed ones in faces/models/.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <string>

#include "maker.h"
#include "toon/base/temporary.h"
#include "toon/face/gltf_io.h"

namespace {

using namespace toon::facegen;

Params pip() {
  Params q;
  q.name = "pip";
  q.skin_u = 104, q.skin_v = 68, q.detail = 1.6f;
  q.head = vec3(0.085f, 0.095f, 0.088f);
  q.jaw_taper = 0.18f, q.chin_drop = 0.004f, q.cheek_puff = 0.07f;
  q.eye_radius = 0.019f, q.eye_spacing = 0.026f, q.eye_height = 0.012f, q.eye_out = 0.55f;
  q.iris_angle = 0.55f, q.pupil_angle = 0.28f;
  q.brow_height = 0.042f, q.brow_width = 0.028f, q.brow_arch = 0.006f, q.brow_thickness = 0.0025f;
  q.nose = vec3(0.011f, 0.0095f, 0.012f), q.nose_height = -0.018f;
  q.mouth_height = -0.045f, q.mouth_width = 0.042f, q.lip_thickness = 0.0055f, q.smile = 0.004f;
  q.ear = vec3(0.006f, 0.02f, 0.014f), q.ear_height = 0.0f;
  q.skin_color = vec3(1.0f, 0.78f, 0.62f), q.iris_color = vec3(0.2f, 0.45f, 0.85f);
  q.lip_color = vec3(0.86f, 0.36f, 0.38f), q.brow_color = vec3(0.3f, 0.18f, 0.1f);
  q.hair_color = vec3(0.45f, 0.25f, 0.12f);
  q.cheek_width = 0.5f;  // a narrower cheek made a fold under the lips, seen turned
  q.fringe_locks = 5, q.fringe_depth = 0.32f, q.fringe_sweep = 0.18f, q.hair_volume = 0.05f;
  q.tufts = 3, q.tuft_length = 0.022f;
  return q;
}

Params olli() {
  Params q;
  q.name = "olli";
  q.skin_u = 176, q.skin_v = 124, q.detail = 2.6f;
  q.head = vec3(0.072f, 0.118f, 0.085f);
  q.jaw_taper = 0.14f, q.chin_drop = 0.012f, q.cheek_puff = 0.03f, q.jaw_round = 0.75f;
  q.eye_radius = 0.016f, q.eye_spacing = 0.024f, q.eye_height = 0.022f, q.eye_out = 0.5f;
  q.iris_angle = 0.5f, q.pupil_angle = 0.25f;
  q.brow_height = 0.05f, q.brow_width = 0.026f, q.brow_arch = 0.004f, q.brow_thickness = 0.003f;
  q.nose = vec3(0.009f, 0.016f, 0.016f), q.nose_height = -0.012f;
  q.mouth_height = -0.05f, q.mouth_width = 0.038f, q.lip_thickness = 0.005f, q.smile = 0.002f;
  q.ear = vec3(0.008f, 0.034f, 0.024f), q.ear_height = 0.05f;
  q.skin_color = vec3(0.93f, 0.72f, 0.55f), q.iris_color = vec3(0.25f, 0.6f, 0.3f);
  q.lip_color = vec3(0.8f, 0.4f, 0.4f), q.brow_color = vec3(0.8f, 0.4f, 0.1f);
  q.hair_color = vec3(0.9f, 0.45f, 0.1f);
  q.fringe_locks = 7, q.fringe_depth = 0.22f, q.fringe_sweep = -0.25f, q.hair_volume = 0.06f;
  q.tufts = 3, q.tuft_length = 0.022f;
  return q;
}

// bo: a bear cub, to show that the faces are not one template: round ears on top, a pale
// muzzle with a dark nose, bead eyes with little white, a tuft of fur on the crown.
Params bo() {
  Params q;
  q.name = "bo";
  q.skin_u = 128, q.skin_v = 84, q.detail = 1.6f;
  q.head = vec3(0.092f, 0.088f, 0.084f);
  q.jaw_taper = 0.08f, q.chin_drop = 0.0f, q.cheek_puff = 0.1f, q.cheek_width = 0.55f;
  q.jaw_round = 0.8f;
  q.muzzle = 0.16f;
  q.eye_radius = 0.014f, q.eye_spacing = 0.03f, q.eye_height = 0.016f, q.eye_out = 0.5f;
  q.iris_angle = 0.78f, q.pupil_angle = 0.42f;
  q.brow_height = 0.04f, q.brow_width = 0.02f, q.brow_arch = 0.003f, q.brow_thickness = 0.003f;
  q.nose = vec3(0.014f, 0.009f, 0.01f), q.nose_height = -0.014f;
  q.mouth_height = -0.04f, q.mouth_width = 0.034f, q.lip_thickness = 0.0045f, q.smile = 0.003f;
  q.ear = vec3(0.008f, 0.024f, 0.0f), q.ear_height = 0.95f, q.ears_on_top = true;
  q.skin_color = vec3(0.66f, 0.44f, 0.26f), q.iris_color = vec3(0.3f, 0.18f, 0.08f);
  q.lip_color = vec3(0.45f, 0.2f, 0.16f), q.brow_color = vec3(0.3f, 0.18f, 0.1f);
  q.hair_color = vec3(0.55f, 0.35f, 0.2f);
  q.muzzle_color = vec3(0.95f, 0.83f, 0.66f), q.nose_color = vec3(0.16f, 0.1f, 0.08f);
  q.inner_ear_color = vec3(0.93f, 0.7f, 0.6f);
  // no cap of hair, only a tuft of fur: a cap that never leaves the crown
  q.hair_cap = false, q.hair_volume = 0.0f, q.tufts = 3, q.tuft_length = 0.016f;
  return q;
}

}  // namespace

// facegen --check DIR: the faces in DIR are the ones this generator makes (same objects, topology
// and materials; positions and points within 1e-6 m, which absorbs libm's last-bit differences
// between machines).
int check(const std::string& dir) {
  int failed = 0;
  for (const Params& q : {pip(), olli(), bo()}) {
    const Face made = makeFace(q);
    const std::string path = dir + "/" + q.name + ".glb";
    auto file = toon::face::loadFace(path);
    if (!file) {
      std::fprintf(stderr, "%s\n", file.error().text().c_str());
      ++failed;
      continue;
    }
    const Face& f = file.value();
    std::string why;
    if (f.objects.size() != made.objects.size()) why = "object count";
    for (size_t i = 0; why.empty() && i < made.objects.size(); ++i) {
      const Object& a = made.objects[i];
      const Object& b = f.objects[i];
      if (a.name != b.name || a.indices != b.indices || a.positions.size() != b.positions.size()) {
        why = "object " + a.name;
        break;
      }
      for (size_t v = 0; v < a.positions.size(); ++v) {
        if (glm::length(a.positions[v] - b.positions[v]) > 1e-6f) why = "positions of " + a.name;
      }
    }
    for (int i = 0; why.empty() && i < toon::fap::kFeaturePointCount; ++i) {
      const auto& a = made.points.position[static_cast<size_t>(i)];
      const auto& b = f.points.position[static_cast<size_t>(i)];
      if (glm::length(vec3(a[0], a[1], a[2]) - vec3(b[0], b[1], b[2])) > 1e-6f)
        why = "feature points";
    }
    if (!why.empty()) {
      std::fprintf(stderr, "%s: differs from what facegen makes (%s); run build/bin/facegen %s\n",
                   path.c_str(), why.c_str(), dir.c_str());
      ++failed;
    }
  }
  return failed > 0 ? 1 : 0;
}

int main(int argc, char** argv) {
  // A signal while a face is saved removes the save's temporary file; the old face stays.
  toon::base::installTemporaryCleanup();
  if (argc == 3 && std::string(argv[1]) == "--check") return check(argv[2]);
  if (argc != 2) {
    std::fprintf(stderr, "usage: facegen OUT_DIR | --check DIR\n");
    return 2;
  }
  for (const Params& q : {pip(), olli(), bo()}) {
    const Face face = makeFace(q);
    size_t vertices = 0;
    for (const Object& o : face.objects)
      vertices += o.positions.size();
    const std::string path = std::string(argv[1]) + "/" + q.name + ".glb";
    if (auto saved = toon::face::saveFace(path, face); !saved) {
      std::fprintf(stderr, "%s\n", saved.error().text().c_str());
      return 1;
    }
    std::printf("%s: %zu objects, %zu vertices, %zu feature points\n", path.c_str(),
                face.objects.size(), vertices, face.points.present.count());
  }
  return 0;
}
