// facegen's parts of a face: the parameters, the grid builder, the skin surface, and a maker with
// one function per facial object (skin, eyes and lids, brows, ears, nose, lips, teeth, tongue, the
// mouth's inside, hair) that adds it to the face with its feature points. Lengths in metres.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "toon/face/face.h"

namespace toon::facegen {

using glm::vec2;
using glm::vec3;
using toon::face::Face;
using toon::face::Object;
inline constexpr float kPi = 3.14159265358979f;

// The shape and colours of one face. Lengths in metres.
struct Params {
  std::string name;
  int skin_u, skin_v;  // skin grid resolution (around, top to bottom)
  int detail;          // resolution multiplier for the small parts
  vec3 head;           // head radii x, y, z
  float jaw_taper;     // how much the lower face narrows toward the chin
  float chin_drop;     // extra length of the chin
  float cheek_puff;    // cheek bulge
  float eye_radius, eye_spacing, eye_height, eye_out;  // eye_out: how far an eyeball pokes out
  float iris_angle, pupil_angle;                       // angular radii on the eyeball (rad)
  float brow_height, brow_width, brow_arch, brow_thickness;
  vec3 nose;  // nose radii
  float nose_height;
  float mouth_height, mouth_width, lip_thickness, smile;
  vec3 ear;  // ear radii (thickness x, height y, depth z)
  float ear_height;
  vec3 skin_color, iris_color, lip_color, brow_color, hair_color;
  // Hair: a cap whose front edge is cut into `fringe_locks` pointed locks hanging
  // `fringe_depth` (rad of latitude) over the forehead, swept sideways by `fringe_sweep` (rad),
  // standing `hair_volume` (share of the head's radius) off the skull on top; `tufts` curved
  // spikes of `tuft_length` (m) on the crown.
  int fringe_locks = 0;
  float fringe_depth = 0, fringe_sweep = 0, hair_volume = 0.035f;
  int tufts = 0;
  float tuft_length = 0;
  bool hair_cap = true;  // false: the tufts alone
  // An animal's face: a muzzle bulging `muzzle` (share of the head's radius) around nose and
  // mouth, in `muzzle_color`; ears on top of the head (round, with an inner ear) instead of at
  // the sides; the nose in `nose_color`.
  float muzzle = 0;
  vec3 muzzle_color{0}, nose_color{0}, inner_ear_color{0};
  bool ears_on_top = false;
  float cheek_width = 0.35f;  // the cheek bulge's angular width, around and down (rad)
  float jaw_round = 1.0f;     // the lower head's superellipse exponent: 1 an ellipsoid, < 1 fuller
};

// Grids of triangles made into one object.
struct Builder {
  std::vector<vec3> p;
  std::vector<vec2> uv;
  std::vector<uint32_t> idx;
  std::vector<toon::face::Submesh> subs;
  std::vector<std::pair<size_t, size_t>> parts;  // each grid's first index and end

  // How one cell is cut into two triangles: along the diagonal from its first corner (u, v) to
  // the opposite one, or (flip) along the other; and each triangle's material.
  struct Cell {
    bool flip;
    int first, second;
  };

  // A (nu+1) × (nv+1) grid of f(u, v) over [0,1]², optionally closed in u, as one submesh.
  void grid(int nu, int nv, const std::function<vec3(float, float)>& f, int material,
            bool closed_u = false, const std::function<bool(float, float)>& keep = nullptr);

  // The same, each cell cut and coloured as cell_of(its centre's u, v) says: one submesh per
  // material, vertices shared.
  void grid(int nu, int nv, const std::function<vec3(float, float)>& f,
            const std::function<Cell(float, float)>& cell_of, bool closed_u = false,
            const std::function<bool(float, float)>& keep = nullptr);

  // Turns every triangle of each grid to face outward (inward where `inward`): a surface's
  // orientation follows from how its grid is parametrised, so it is decided from the signed
  // volume about the object's centre instead (a closed grid's is the same about any point).
  void orient(bool inward);

  // The grids as one object named `name` (its kind from the name), oriented, with smooth
  // normals (vertices at one position share theirs).
  Object object(const std::string& name, bool inward = false);
};

// The muzzle's shape at (th, ph) in rad: 1 at its middle, fading around; 0 without a muzzle.
float muzzleBump(const Params& q, float th, float ph);

// The muzzle's edge function at (th, ph) in rad: 0 on the edge (the boundary of its colour),
// negative inside.
float muzzleEdge(float th, float ph);

// The head's skin surface at longitude th (0 = front, +: toward the face's left) and latitude ph
// (rad), in metres.
vec3 skinAt(const Params& q, float th, float ph);

// The skin point straight in front of (x, y) (metres), found by searching the grid parameters;
// they come back through out_th and out_ph where given.
vec3 skinFront(const Params& q, float x, float y, float* out_th = nullptr, float* out_ph = nullptr);

// The skin's unit normal at (th, ph) in rad.
vec3 skinNormal(const Params& q, float th, float ph);

// Adds a material of colour `color` (RGB 0..1) to the face and returns its index.
int addMaterial(Face& f, const std::string& name, vec3 color);

// Adds an object to the face, with its node.
void addObject(Face& f, Object o);

// The nearest vertex of an object to a point (metres): driven feature points sit on vertices.
vec3 snap(const Object& o, vec3 q);

// One eye: side 0 is the face's left (+x), 1 its right; the eyeball's centre and radius (m).
struct Eye {
  int side;
  float sx;       // +1 on the left, -1 on the right
  std::string L;  // "L" or "R", as its objects' names end
  vec3 c;
  float r;
};

// A face being made: the face so far, its materials, and its feature points (by name, "3.5")
// with the objects they belong to. Each add function adds one facial object (or points on one),
// in the order makeFace calls them; the skin comes first.
struct Maker {
  // A face with its name and materials, and no objects yet.
  explicit Maker(const Params& params);

  const Params& q;
  Face f;
  int m_skin, m_white, m_iris, m_pupil, m_lip, m_brow, m_teeth, m_tongue, m_cavity, m_hair, m_lash;
  bool animal;                               // a muzzle: an animal's face
  int m_muzzle, m_nose, m_inner_ear;         // m_skin where the face has none of its own
  std::map<std::string, vec3> fp;            // feature points by name
  std::map<std::string, std::string> owner;  // their objects' names
  int skin_index = -1;                       // the skin's object, once added
  vec3 mouth_centre{0};  // the skin point in front of the mouth, once the skin is added

  // Grid steps for `n` at the face's detail, at least 3.
  int res(float n) const;
  // Sets feature point `name` to the skin's vertex nearest the skin point in front of (x, y).
  void skinPoint(const std::string& name, float x, float y);

  void addSkin();  // the skin, with the mouth opening cut out
  // The eye on `side` (0 left, 1 right).
  Eye eye(int side) const;
  void addEyeball(const Eye& this_eye);     // white, iris and pupil
  void addLids(const Eye& this_eye);        // the upper and the lower lid
  void addEyeCorners(const Eye& this_eye);  // eye corners and outer lid points (not moved by FAPs)
  void addBrow(int side);
  void addEar(int side);
  void addCheekPoints(int side);
  void addNose();
  void addLips();
  void addTeeth();
  void addTongue();
  void addMouthCavity();
  void addHair();
  void addSkinPoints();  // the rest of the skin's points: chin, jaw, forehead, top of the head
  void addPointNodes();  // every feature point as an empty node under its object
};

// The face `q` describes, made deterministically (the same build gives the same bytes).
Face makeFace(const Params& q);

}  // namespace toon::facegen
