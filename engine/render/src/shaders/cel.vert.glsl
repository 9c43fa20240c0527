// SPDX-License-Identifier: GPL-3.0-or-later
// The cel renderer's vertex stage, shared by every program (renderer.cpp compiles it after a
// "#version 330 core" line and its defines); OUTLINE (the outline pass) pushes the hull's back
// faces out along their normals on screen.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
uniform mat4 view_proj;
#ifdef OUTLINE
uniform float outline;  // pixels: the hull's back faces pushed out this far on screen
uniform vec2 viewport;  // pixels
uniform vec3 camera;    // its position
#else
out vec3 v_normal;
out vec3 v_position;
out vec2 v_uv;
#endif
void main() {
  vec4 c = view_proj * vec4(position, 1.0);
#ifdef OUTLINE
  // Along the normal as it appears on screen, a constant number of pixels: the outline is as
  // wide near and far, zoomed in and out.
  vec4 n = view_proj * vec4(position + normal * 0.01, 1.0);
  vec2 dir = n.xy / n.w - c.xy / c.w;
  float len = length(dir);
  // Scaled by how far the normal lies across the view (1 at the silhouette, 0 facing the
  // camera), so faces seen head-on are not thrown about by a direction that is nearly zero.
  float across = length(cross(normalize(normal), normalize(camera - position)));
  if (len > 1e-9) c.xy += dir / len * (2.0 * outline * across / viewport) * c.w;
#else
  v_normal = normal;
  v_position = position;
  v_uv = uv;
#endif
  gl_Position = c;
}
