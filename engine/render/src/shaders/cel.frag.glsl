// SPDX-License-Identifier: GPL-3.0-or-later
// Cel shading: the diffuse light in a few flat bands (their edges smoothed over a pixel), and a
// flat colour for the outline pass (OUTLINE). TEXTURED multiplies a texture into the colour. An
// eye (EYE) is shaded as the sphere it is: its normal from its centre, white, iris and pupil
// chosen by the angle from its axis (round discs at any size, their edges smoothed over a pixel)
// and a hard-edged white highlight where the light's reflection meets the camera, the cartoon
// catch-light. Each is its own program: llvmpipe runs both sides of a branch, so one shader with
// switches paid for the eye's and the texture's work on every pixel of the face.
out vec4 frag;
uniform vec3 color;
#ifdef OUTLINE
void main() { frag = vec4(color, 1.0); }
#else
in vec3 v_normal;
in vec3 v_position;
in vec2 v_uv;
uniform vec3 light;
uniform float bands;
#ifdef TEXTURED
uniform sampler2D tex;
#endif
#ifdef GLOSS
uniform vec3 camera;
#endif
#ifdef EYE
uniform vec3 eye_centre;
uniform float eye_radius;
uniform vec3 eye_axis;
uniform vec2 eye_angles;  // iris, pupil: angular radii (rad)
uniform vec3 iris_color;
uniform vec3 pupil_color;
#endif
// The tone of light d (0..1) in `bands` steps, each step's edge smoothed over about a pixel.
float tone(float d) {
  float x = d * bands + 0.35;
  float w = max(fwidth(x), 1e-4);
  float f = fract(x);
  float step_ = floor(x) + smoothstep(1.0 - w, 1.0, f);
  return min(step_ / bands, 1.0);
}
void main() {
  vec3 surface = v_position;
#ifdef EYE
  // Where the camera's ray through this fragment of the ball's mesh meets the true sphere: the
  // mesh's flat facets lie inside it, so the ray always does. The iris, the pupil and the shading
  // are then round however coarse the mesh is and however big the eye is drawn.
  vec3 ray = normalize(v_position - camera);
  vec3 oc = camera - eye_centre;
  float b = dot(oc, ray);
  float h = b * b - (dot(oc, oc) - eye_radius * eye_radius);
  surface = camera + ray * (-b - sqrt(max(h, 0.0)));
  vec3 n = normalize(surface - eye_centre);
  float a = acos(clamp(dot(n, eye_axis), -1.0, 1.0));
  float w = max(fwidth(a), 1e-4);
  float in_iris = 1.0 - smoothstep(eye_angles.x - w, eye_angles.x + w, a);
  float in_pupil = 1.0 - smoothstep(eye_angles.y - w, eye_angles.y + w, a);
  // a thin darker ring at the iris's edge, as cartoon eyes draw it
  float rim = smoothstep(eye_angles.x - 0.12, eye_angles.x - 0.02, a) * in_iris;
  vec3 iris = mix(iris_color, iris_color * 0.55, rim);
  vec3 base = mix(mix(color, iris, in_iris), pupil_color, in_pupil);
#else
  vec3 n = normalize(v_normal);
#ifdef TEXTURED
  vec3 base = color * texture(tex, v_uv).rgb;
#else
  vec3 base = color;
#endif
#endif
  vec3 lit = base * mix(0.72, 1.0, tone(max(dot(n, light), 0.0)));
#ifdef GLOSS
  vec3 half_way = normalize(light + normalize(camera - surface));
  float g = dot(n, half_way);
  float wg = max(fwidth(g), 1e-4);
  lit = mix(lit, vec3(1.0), smoothstep(0.985 - wg, 0.985 + wg, g));
#endif
  frag = vec4(lit, 1.0);
}
#endif
