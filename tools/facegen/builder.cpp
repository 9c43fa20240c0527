// facegen: grids of triangles made into objects, and adding objects and materials to a face.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "maker.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace toon::facegen {

void Builder::grid(int nu, int nv, const std::function<vec3(float, float)>& f, int material,
                   bool closed_u, const std::function<bool(float, float)>& keep) {
  grid(
      nu, nv, f,
      [material](float, float) {
        return Cell{false, material, material};
      },
      closed_u, keep);
}

void Builder::grid(int nu, int nv, const std::function<vec3(float, float)>& f,
                   const std::function<Cell(float, float)>& cell_of, bool closed_u,
                   const std::function<bool(float, float)>& keep) {
  const auto base = static_cast<uint32_t>(p.size());
  const int cols = closed_u ? nu : nu + 1;
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i < cols; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(nu);
      const float v = static_cast<float>(j) / static_cast<float>(nv);
      p.push_back(f(u, v));
      uv.push_back(vec2(u, v));
    }
  }
  const size_t first = idx.size();
  std::map<int, std::vector<uint32_t>> cells;  // by material
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const float uc = (static_cast<float>(i) + 0.5f) / static_cast<float>(nu);
      const float vc = (static_cast<float>(j) + 0.5f) / static_cast<float>(nv);
      if (keep && !keep(uc, vc)) continue;
      const auto at = [&](int ii, int jj) {
        return base + static_cast<uint32_t>(jj * cols + (closed_u ? ii % nu : ii));
      };
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      const Cell cell = cell_of(uc, vc);
      std::vector<uint32_t>& first_out = cells[cell.first];
      if (cell.flip)
        first_out.insert(first_out.end(), {a, b, d});
      else
        first_out.insert(first_out.end(), {a, b, c});
      std::vector<uint32_t>& second_out = cells[cell.second];
      if (cell.flip)
        second_out.insert(second_out.end(), {b, c, d});
      else
        second_out.insert(second_out.end(), {a, c, d});
    }
  }
  for (const auto& [material, indices] : cells) {
    toon::face::Submesh s;
    s.first_index = static_cast<uint32_t>(idx.size());
    s.material = material;
    idx.insert(idx.end(), indices.begin(), indices.end());
    s.index_count = static_cast<uint32_t>(indices.size());
    subs.push_back(s);
  }
  parts.emplace_back(first, idx.size());
}

void Builder::orient(bool inward) {
  vec3 c(0);
  for (const vec3& q : p)
    c += q;
  c /= static_cast<float>(std::max<size_t>(1, p.size()));
  for (const auto& [first, end] : parts) {
    double volume = 0;
    for (size_t t = first; t + 2 < end; t += 3) {
      const vec3 a = p[idx[t]] - c, b = p[idx[t + 1]] - c, e = p[idx[t + 2]] - c;
      volume += static_cast<double>(glm::dot(a, glm::cross(b, e)));
    }
    if ((volume < 0) != inward) {
      for (size_t t = first; t + 2 < end; t += 3)
        std::swap(idx[t + 1], idx[t + 2]);
    }
  }
}

Object Builder::object(const std::string& name, bool inward) {
  orient(inward);
  Object o;
  o.name = name;
  o.kind = toon::face::objectKindByName(name);
  o.positions = p;
  o.uvs = uv;
  o.indices = idx;
  o.submeshes = subs;
  // Smooth normals; vertices at one position (seams, poles) share theirs.
  std::vector<vec3> n(p.size(), vec3(0));
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    const vec3 fn = glm::cross(p[idx[t + 1]] - p[idx[t]], p[idx[t + 2]] - p[idx[t]]);
    for (int k = 0; k < 3; ++k)
      n[idx[t + static_cast<size_t>(k)]] += fn;
  }
  std::map<std::tuple<int, int, int>, vec3> shared;
  auto key = [](vec3 q) {
    return std::make_tuple(static_cast<int>(std::lround(q.x * 1e6f)),
                           static_cast<int>(std::lround(q.y * 1e6f)),
                           static_cast<int>(std::lround(q.z * 1e6f)));
  };
  for (size_t i = 0; i < p.size(); ++i)
    shared[key(p[i])] += n[i];
  o.normals.resize(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const vec3 s = shared[key(p[i])];
    const float len = glm::length(s);
    o.normals[i] = len > 1e-20f ? s / len : vec3(0, 0, 1);
  }
  return o;
}

int addMaterial(Face& f, const std::string& name, vec3 color) {
  toon::face::Material m;
  m.name = name;
  m.base_color = glm::vec4(color, 1.0f);
  f.materials.push_back(m);
  return static_cast<int>(f.materials.size()) - 1;
}

void addObject(Face& f, Object o) {
  toon::face::Node n;
  n.name = o.name;
  n.object = static_cast<int>(f.objects.size());
  o.node = static_cast<int>(f.nodes.size());
  f.nodes.push_back(n);
  f.objects.push_back(std::move(o));
}

vec3 snap(const Object& o, vec3 q) {
  vec3 best = o.positions[0];
  for (const vec3& p : o.positions) {
    if (glm::length(p - q) < glm::length(best - q)) best = p;
  }
  return best;
}

}  // namespace toon::facegen
