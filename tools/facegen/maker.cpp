// facegen: a face made part by part.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace toon::facegen {

Maker::Maker(const Params& params) : q(params) {
  f.name = q.name;
  f.point_object.fill(-1);
  m_skin = addMaterial(f, "skin", q.skin_color);
  m_white = addMaterial(f, "eye white", vec3(0.96f, 0.96f, 0.94f));
  m_iris = addMaterial(f, "iris", q.iris_color);
  m_pupil = addMaterial(f, "pupil", vec3(0.02f, 0.02f, 0.03f));
  m_lip = addMaterial(f, "lips", q.lip_color);
  m_brow = addMaterial(f, "brows", q.brow_color);
  m_teeth = addMaterial(f, "teeth", vec3(0.97f, 0.95f, 0.88f));
  m_tongue = addMaterial(f, "tongue", vec3(0.85f, 0.35f, 0.38f));
  m_cavity = addMaterial(f, "mouth cavity", vec3(0.25f, 0.05f, 0.07f));
  m_hair = addMaterial(f, "hair", q.hair_color);
  m_lash = addMaterial(f, "lashes", vec3(0.13f, 0.08f, 0.07f));
  animal = q.muzzle > 0;
  m_muzzle = animal ? addMaterial(f, "muzzle", q.muzzle_color) : m_skin;
  m_nose = animal ? addMaterial(f, "nose", q.nose_color) : m_skin;
  m_inner_ear = q.ears_on_top ? addMaterial(f, "inner ear", q.inner_ear_color) : m_skin;
}

int Maker::res(float n) const {
  const float d = q.detail;
  return std::max(3, static_cast<int>(std::lround(n * d)));
}

void Maker::addPointNodes() {
  // Feature points as empty nodes under their objects.
  for (const auto& [name, pos] : fp) {
    const auto id = toon::fap::featurePointByName(name);
    if (!id) {
      std::fprintf(stderr, "facegen: bad point %s\n", name.c_str());
      std::exit(1);
    }
    const auto i = static_cast<size_t>(*toon::fap::featurePointIndex(*id));
    f.points.present.set(i);
    f.points.position[i] = {pos.x, pos.y, pos.z};
    toon::face::Node n;
    n.name = "fp." + name;
    n.feature_point = static_cast<int>(i);
    n.local = glm::mat4(1.0f);
    n.local[3] = glm::vec4(pos, 1.0f);
    const std::string o = owner.count(name) ? owner[name] : "skin";
    for (size_t k = 0; k < f.objects.size(); ++k) {
      if (f.objects[k].name == o) {
        n.parent = f.objects[k].node;
        f.point_object[i] = static_cast<int>(k);
      }
    }
    f.nodes.push_back(n);
  }
}

Face makeFace(const Params& q) {
  Maker m(q);
  m.addSkin();
  for (int side = 0; side < 2; ++side) {
    const Eye e = m.eye(side);
    m.addEyeball(e);
    m.addLids(e);
    m.addEyeCorners(e);
    m.addBrow(side);
    m.addEar(side);
    m.addCheekPoints(side);
  }
  m.addNose();
  m.addLips();
  m.addTeeth();
  m.addTongue();
  m.addMouthCavity();
  m.addHair();
  m.addSkinPoints();
  m.addPointNodes();
  return std::move(m.f);
}

}  // namespace toon::facegen
