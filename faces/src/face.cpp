// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/face/face.h"

#include <array>
#include <cassert>
#include <cctype>

namespace toon::face {
namespace {

struct KindName {
  std::string_view name;  // normalised: lower case, '.' separators
  ObjectKind kind;
};

// Canonical names first (objectKindName returns those), then aliases.
constexpr std::array<KindName, 44> kNames = {{
    {"skin", ObjectKind::skin},
    {"eye.l", ObjectKind::eyeball_l},
    {"eye.r", ObjectKind::eyeball_r},
    {"lid.upper.l", ObjectKind::lid_upper_l},
    {"lid.upper.r", ObjectKind::lid_upper_r},
    {"lid.lower.l", ObjectKind::lid_lower_l},
    {"lid.lower.r", ObjectKind::lid_lower_r},
    {"brow.l", ObjectKind::brow_l},
    {"brow.r", ObjectKind::brow_r},
    {"nose", ObjectKind::nose},
    {"lip.upper", ObjectKind::lip_upper},
    {"lip.lower", ObjectKind::lip_lower},
    {"mouth", ObjectKind::mouth},
    {"teeth.upper", ObjectKind::teeth_upper},
    {"teeth.lower", ObjectKind::teeth_lower},
    {"tongue", ObjectKind::tongue},
    {"ear.l", ObjectKind::ear_l},
    {"ear.r", ObjectKind::ear_r},
    {"hair", ObjectKind::hair},
    {"mouth.cavity", ObjectKind::mouth_cavity},
    // aliases
    {"head", ObjectKind::skin},
    {"face", ObjectKind::skin},
    {"eyeball.l", ObjectKind::eyeball_l},
    {"eyeball.r", ObjectKind::eyeball_r},
    {"eyelid.upper.l", ObjectKind::lid_upper_l},
    {"eyelid.upper.r", ObjectKind::lid_upper_r},
    {"eyelid.lower.l", ObjectKind::lid_lower_l},
    {"eyelid.lower.r", ObjectKind::lid_lower_r},
    {"upper.lid.l", ObjectKind::lid_upper_l},
    {"upper.lid.r", ObjectKind::lid_upper_r},
    {"lower.lid.l", ObjectKind::lid_lower_l},
    {"lower.lid.r", ObjectKind::lid_lower_r},
    {"eyebrow.l", ObjectKind::brow_l},
    {"eyebrow.r", ObjectKind::brow_r},
    {"upper.lip", ObjectKind::lip_upper},
    {"lower.lip", ObjectKind::lip_lower},
    {"lips", ObjectKind::mouth},
    {"upper.teeth", ObjectKind::teeth_upper},
    {"lower.teeth", ObjectKind::teeth_lower},
    {"teeth.top", ObjectKind::teeth_upper},
    {"teeth.bottom", ObjectKind::teeth_lower},
    {"cavity", ObjectKind::mouth_cavity},
    {"mouth.inside", ObjectKind::mouth_cavity},
    {"oral.cavity", ObjectKind::mouth_cavity},
}};

std::string normalised(std::string_view name) {
  std::string s;
  for (char c : name) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    s += (l == '_' || l == '-' || l == ' ') ? '.' : l;
  }
  // Blender's duplicate suffix ".001".
  if (s.size() > 4 && s[s.size() - 4] == '.' &&
      std::isdigit(static_cast<unsigned char>(s.back())) &&
      std::isdigit(static_cast<unsigned char>(s[s.size() - 2])) &&
      std::isdigit(static_cast<unsigned char>(s[s.size() - 3]))) {
    s.resize(s.size() - 4);
  }
  // "left"/"right" as words.
  auto replace_word = [&](std::string_view word, std::string_view by) {
    for (size_t at = 0; (at = s.find(word, at)) != std::string::npos;) {
      const bool starts = at == 0 || s[at - 1] == '.';
      const bool ends = at + word.size() == s.size() || s[at + word.size()] == '.';
      if (starts && ends) {
        s.replace(at, word.size(), by);
        at += by.size();
      } else {
        at += word.size();
      }
    }
  };
  replace_word("left", "l");
  replace_word("right", "r");
  // "l.eye" → "eye.l": a leading side moves to the end.
  if (s.size() > 2 && (s[0] == 'l' || s[0] == 'r') && s[1] == '.') s = s.substr(2) + "." + s[0];
  return s;
}

}  // namespace

std::string_view objectKindName(ObjectKind kind) {
  static constexpr std::array<std::string_view, kObjectKindCount> kCanonical = {"",
                                                                                "skin",
                                                                                "eye.L",
                                                                                "eye.R",
                                                                                "lid.upper.L",
                                                                                "lid.upper.R",
                                                                                "lid.lower.L",
                                                                                "lid.lower.R",
                                                                                "brow.L",
                                                                                "brow.R",
                                                                                "nose",
                                                                                "lip.upper",
                                                                                "lip.lower",
                                                                                "mouth",
                                                                                "teeth.upper",
                                                                                "teeth.lower",
                                                                                "tongue",
                                                                                "ear.L",
                                                                                "ear.R",
                                                                                "hair",
                                                                                "mouth.cavity"};
  return kCanonical[static_cast<size_t>(kind)];
}

ObjectKind objectKindByName(std::string_view node_name) {
  const std::string n = normalised(node_name);
  for (const KindName& k : kNames) {
    if (k.name == n) return k.kind;
  }
  return ObjectKind::extra;
}

glm::mat4 worldTransform(const Face& face, int node) {
  glm::mat4 m(1.0f);
  for (int n = node, guard = 0; n >= 0 && guard < static_cast<int>(face.nodes.size()); ++guard) {
    m = face.nodes[static_cast<size_t>(n)].local * m;
    n = face.nodes[static_cast<size_t>(n)].parent;
  }
  return m;
}

std::optional<int> findObject(const Face& face, ObjectKind kind) {
  for (size_t i = 0; i < face.objects.size(); ++i) {
    if (face.objects[i].kind == kind) return static_cast<int>(i);
  }
  return std::nullopt;
}

bool hasPoint(const Face& face, fap::FeaturePointId id) {
  const std::optional<int> i = fap::featurePointIndex(id);
  return i && face.points.present[static_cast<size_t>(*i)];
}

glm::vec3 pointPosition(const Face& face, fap::FeaturePointId id) {
  const std::optional<int> i = fap::featurePointIndex(id);
  assert(i && face.points.present[static_cast<size_t>(*i)] && "pointPosition: point missing");
  const auto& p = face.points.position[static_cast<size_t>(*i)];
  return {p[0], p[1], p[2]};
}

}  // namespace toon::face
