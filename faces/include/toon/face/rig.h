// toon::face::Rig, what a face needs to move: built once at load, read every frame by deform().
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "toon/base/result.h"
#include "toon/face/face.h"
#include "toon/face/feature_triangles.h"
#include "toon/fap/fap_table.h"
#include "toon/fap/fapu.h"

namespace toon::face {

// How an object moves.
enum class ObjectMotion : uint8_t {
  fixed,       // with the skull only (upper teeth, mouth cavity, hair, extras)
  propagated,  // each vertex follows its feature-point triangle (skin, lips, nose, brows, ears)
  eyeball,     // turns about its centre (yaw, pitch), moves in depth, dilates its pupil
  eyelid,      // closes over the eyeball by turning whole about the eyeball's centre
  jaw,         // rigidly with the jaw (lower teeth)
  tongue,      // with the jaw, bent by the tongue FAPs
};

// Vertices [first, first + count) of an object share one feature-point triangle: their
// displacement is w0·d[point[0]] + w1·d[point[1]] + w2·d[point[2]]. A run with point[0] = kNoPoint
// does not move.
struct Run {
  uint32_t first = 0;
  uint32_t count = 0;
  std::array<uint8_t, 3> point{};  // rig point indices (rigPointIndex)
};
inline constexpr uint8_t kNoPoint = 0xff;

// The binding of one object, its vertices reordered so that runs are contiguous.
struct ObjectRig {
  int object = -1;  // into Face::objects
  ObjectMotion motion = ObjectMotion::fixed;
  int side = 0;                         // eyes and lids: 0 left, 1 right
  bool upper_lid = false;               // eyelids: upper (true) or lower
  std::vector<uint32_t> source;         // rig vertex i is the object's vertex source[i]
  std::vector<glm::vec3> rest;          // #V neutral positions, rig order, metres
  std::vector<glm::vec3> rest_normals;  // #V neutral normals
  std::vector<float> inv_area;  // #V 1 / |sum of the rest triangle normals around it| (0 if 0)
  std::vector<glm::vec3> rest_face_normals;  // #T rest triangle normals (× 2 area)
  std::vector<uint32_t> indices;             // triangles in rig order
  std::vector<Run> runs;                     // propagated and tongue objects
  std::vector<float> w0, w1, w2;             // #V weights of each vertex's triangle corners
  std::vector<uint32_t> pupil_vertices;      // eyeballs: the pupil's vertices, rig order
  std::vector<uint8_t> outside;              // #V: 1 where the vertex lay outside every triangle
  // #V, propagated and tongue objects: how much of the jaw's turn the vertex takes (1 on the chin
  // and jaw, 0 on the upper face; jawWeight). Empty where no vertex takes any.
  std::vector<float> jaw;
};

// Per-eye geometry the rigid motions turn about.
struct EyeRig {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  glm::vec3 pupil_centre{0.0f};  // FP 3.5 or 3.6
};

// The cylindrical projection of Kurihara and Arai the binding works in: the angle about the head's
// vertical axis (x0, z0), scaled to a length, and the height.
struct CylinderProjection {
  float x0 = 0, z0 = 0, scale = 1;
  glm::vec2 operator()(const glm::vec3& p) const;
};

struct Rig {
  CylinderProjection projection;                    // how vertices met their triangles
  fap::FapUnits units;                              // the face's FAPU distances
  std::array<glm::vec3, kRigPointCount> points{};   // neutral feature points and the glabella
  std::array<EyeRig, 2> eyes{};                     // left, right
  glm::vec3 head_pivot{0.0f};                       // FP 7.1
  float tongue_half_width = 0.0f;                   // half the distance 6.3–6.4
  std::vector<ObjectRig> objects;                   // one per Face object, same order
  std::array<uint8_t, fap::kFapCount> fap_point{};  // rig point index each FAP moves
  float fade_radius = 0.0f;                         // outside rule: displacement fades to 0 here
  std::vector<glm::vec2> mouth_line;  // in the projection, sorted by x (belowMouthLine)
  glm::vec3 jaw_hinge{0.0f};          // a point of the jaw's left–right hinge axis (buildRig)
  std::array<float, kRigPointCount> jaw_point_weight{};  // jawWeight at each neutral rig point
};

// Builds the rig of a face: FAPU, feature-point triangles bound per vertex, rigid pivots. Fails,
// saying what to add, where the face cannot be animated (missing feature points or objects).
base::Result<Rig> buildRig(const Face& face);

// Whether a point of the projection (rig.projection of a neutral position) lies under the mouth
// line — corner to corner along the middle of the closed lips, on along the jaw — and so belongs
// to the lower face (lower lip, chin, jaw). The one definition the rig and retargeting share.
bool belowMouthLine(const Rig& rig, glm::vec2 q);

// Which lip a vertex belongs to, for jawWeight: the lower lip turns with the jaw even where it
// lies above the mouth line, the upper lip never does between the mouth corners.
enum class LipSide : uint8_t { none, upper, lower };

// The share of the jaw's turn (0..1) a neutral point takes: 1 under the mouth line between the
// mouth corners (chin, jaw, lower lip, the jaw's underside), 0 above it; beyond the corners a fan
// about each corner fades it from the jaw to the cheek, and in depth it fades to 0 from the jaw
// corners 2.13/2.14 back to the ears' contact points, towards the hinge. Continuous everywhere
// but across the lips' slit and at the mouth corners themselves (0.5 there).
float jawWeight(const Rig& rig, glm::vec3 p, LipSide lip = LipSide::none);

// Feature points the rig needs: the eight FAPU points, the pivots and the triangles' corners that
// FAPs move. A face missing any of them cannot be animated.
std::vector<fap::FeaturePointId> requiredPoints();

}  // namespace toon::face
