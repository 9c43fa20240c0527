// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/render/renderer.h"

#include "antialias.h"
#include "decode_image.h"
// The GLSL of src/shaders/, as strings made at build time (engine/render/CMakeLists.txt).
#include "shaders/cel.frag.glsl.h"
#include "shaders/cel.vert.glsl.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <optional>

namespace toon::render {
namespace {

GLuint compile(GLenum kind, const std::string& defines, const char* source, std::string& log) {
  const GLuint s = glCreateShader(kind);
  const std::string version = "#version 330 core\n" + defines;
  const char* parts[2] = {version.c_str(), source};
  glShaderSource(s, 2, parts, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[1024];
    glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
    log = buf;
  }
  return s;
}

// A buffer of vec3s bound to attribute `location` of the bound vertex array; draw() rewrites it
// each frame.
GLuint vec3Attribute(GLuint location, const std::vector<glm::vec3>& data) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(glm::vec3)),
               data.data(), GL_DYNAMIC_DRAW);
  glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(location);
  return buffer;
}

void rewrite(GLuint buffer, const glm::vec3* data, size_t count) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(count * sizeof(glm::vec3)), data);
}

}  // namespace

struct Renderer::Gl {
  // A linked program and the places of its uniforms (-1 where it has none: GL ignores those).
  struct Program {
    GLuint id = 0;
    GLint view_proj = -1, outline = -1, viewport = -1, camera = -1, color = -1, light = -1,
          bands = -1, tex = -1, eye_centre = -1, eye_radius = -1, eye_axis = -1, eye_angles = -1,
          iris_color = -1, pupil_color = -1;
  };
  struct Part {
    uint32_t first, count;
    glm::vec3 color;
    GLuint texture = 0;  // 0: the colour alone
  };
  // An eyeball drawn analytically: its rest geometry, and three of its vertices whose posed
  // positions give its rigid motion each frame.
  struct Eye {
    // The centre and the axis in the frame of three of its vertices (frameOf), fixed at load:
    // each frame they follow those vertices' posed positions.
    std::array<uint32_t, 3> ref{};  // rig vertices
    glm::vec3 centre{0.0f}, axis{0, 0, 1};
    float radius = 0;           // the sphere's, in face units: its vertices' mean distance
    float iris = 0, pupil = 0;  // angular radii, rad
    glm::vec3 iris_color{0.3f}, pupil_color{0.02f}, white_color{0.97f};
  };
  struct Mesh {
    GLuint vao = 0, positions = 0, normals = 0, uvs = 0, indices = 0;
    size_t vertices = 0;
    std::vector<Part> parts;
    bool outline = true;
    bool gloss = false;
    std::optional<Eye> eye;
  };
  Program outline, cel, textured, gloss, eye;
  // present()'s picture as GL reads it (bottom row first); the filter's scratch.
  std::vector<uint8_t> raw, scratch;
  // Drawn into `fbo`: multisampled where MSAA resolves it into `resolved`; for the post pass read
  // back, filtered (antialias) and, for a window, uploaded into `resolved`'s texture.
  GLuint fbo = 0, color = 0, color_texture = 0, depth = 0, resolved = 0, resolved_color = 0;
  AntiAliasing aa = AntiAliasing::post;
  int samples = 1;
  std::vector<Mesh> meshes;
  // The order the faces pass draws the meshes in: the skin last, so that where hair, brows, nose,
  // lips and lids lie on it, it fails the depth test before it is shaded (on llvmpipe about 5 % of
  // a frame's processor time; the picture is the same).
  std::vector<size_t> order;
  std::vector<GLuint> textures;  // per face image, 0 where no material uses it
  glm::mat4 view_proj{1.0f};
  glm::vec3 camera{0, 0, 1};
  glm::vec3 light{0, 0, 1};
  glm::vec3 centre{0.0f};  // of the face's bounds
  float radius = 1.0f;

  // The framebuffer the finished picture is read from.
  GLuint picture() const { return aa == AntiAliasing::msaa ? resolved : fbo; }

  // The framebuffers' colour and depth storage at a size.
  void allocate(int width, int height) {
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    // (0, not 1, for none: a driver may round 1 up to its smallest multisampled count)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, aa == AntiAliasing::msaa ? samples : 0,
                                     GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, aa == AntiAliasing::msaa ? samples : 0,
                                     GL_DEPTH_COMPONENT24, width, height);
    if (aa == AntiAliasing::post) {
      glBindTexture(GL_TEXTURE_2D, color_texture);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   nullptr);
      glBindTexture(GL_TEXTURE_2D, 0);
    } else if (aa == AntiAliasing::msaa) {
      glBindRenderbuffer(GL_RENDERBUFFER, resolved_color);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    }
  }
};

namespace {

// Compiles and links a program from the shared sources with `defines`; its uniforms' places.
base::Result<Renderer::Gl::Program> program(const char* vertex, const char* fragment,
                                            const std::string& defines) {
  std::string log;
  const GLuint vs = compile(GL_VERTEX_SHADER, defines, vertex, log);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, defines, fragment, log);
  Renderer::Gl::Program p;
  p.id = glCreateProgram();
  glAttachShader(p.id, vs);
  glAttachShader(p.id, fs);
  glLinkProgram(p.id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(p.id, GL_LINK_STATUS, &linked);
  if (log.empty() && !linked) {
    char buf[1024];
    glGetProgramInfoLog(p.id, sizeof buf, nullptr, buf);
    log = buf;
  }
  if (!log.empty()) {
    glDeleteProgram(p.id);
    return base::plainError("shader (" + defines + "): " + log);
  }
  auto at = [&](const char* name) { return glGetUniformLocation(p.id, name); };
  p.view_proj = at("view_proj");
  p.outline = at("outline");
  p.viewport = at("viewport");
  p.camera = at("camera");
  p.color = at("color");
  p.light = at("light");
  p.bands = at("bands");
  p.tex = at("tex");
  p.eye_centre = at("eye_centre");
  p.eye_radius = at("eye_radius");
  p.eye_axis = at("eye_axis");
  p.eye_angles = at("eye_angles");
  p.iris_color = at("iris_color");
  p.pupil_color = at("pupil_color");
  return p;
}

// An orthonormal frame of three points (columns).
glm::mat3 frameOf(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 e1 = glm::normalize(b - a);
  const glm::vec3 e2 = glm::normalize(glm::cross(e1, c - a));
  return glm::mat3(e1, e2, glm::cross(e2, e1));
}

// The analytic eye of an eyeball whose materials name its iris and pupil ("iris", "pupil" in the
// name); nullopt where it has none (then its mesh colours show as they are).
std::optional<Renderer::Gl::Eye> eyeOf(const face::Face& face, const face::Object& obj,
                                       const face::ObjectRig& o) {
  if (o.rest.size() < 3) return std::nullopt;
  std::vector<uint32_t> iris, pupil;
  Renderer::Gl::Eye eye;
  for (const face::Submesh& s : obj.submeshes) {
    if (s.material < 0) continue;
    const face::Material& mat = face.materials[static_cast<size_t>(s.material)];
    std::vector<uint32_t>* into = mat.name.find("pupil") != std::string::npos  ? &pupil
                                  : mat.name.find("iris") != std::string::npos ? &iris
                                                                               : nullptr;
    if (into == nullptr) {
      eye.white_color = glm::vec3(mat.base_color);  // the rest of the ball: its white
      continue;
    }
    (into == &pupil ? eye.pupil_color : eye.iris_color) = glm::vec3(mat.base_color);
    for (uint32_t k = s.first_index; k < s.first_index + s.index_count; ++k)
      into->push_back(o.indices[k]);
  }
  if (iris.empty() || pupil.empty()) return std::nullopt;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : o.rest) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  eye.centre = 0.5f * (lo + hi);
  for (const glm::vec3& p : o.rest)
    eye.radius += glm::length(p - eye.centre) / static_cast<float>(o.rest.size());
  glm::vec3 front(0.0f);
  for (uint32_t v : pupil)
    front += o.rest[v];
  front /= static_cast<float>(pupil.size());
  if (glm::length(front - eye.centre) < 1e-9f) return std::nullopt;
  eye.axis = glm::normalize(front - eye.centre);
  auto angle = [&](uint32_t v) {
    return std::acos(
        std::clamp(glm::dot(glm::normalize(o.rest[v] - eye.centre), eye.axis), -1.0f, 1.0f));
  };
  for (uint32_t v : iris)
    eye.iris = std::max(eye.iris, angle(v));
  for (uint32_t v : pupil)
    eye.pupil = std::max(eye.pupil, angle(v));
  // Three far-apart vertices follow the eyeball's rigid motion: the frontmost, and the two most
  // off the axis in perpendicular directions.
  const glm::vec3 u = glm::normalize(
      glm::cross(eye.axis, std::abs(eye.axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
  const glm::vec3 w = glm::cross(eye.axis, u);
  const glm::vec3 dirs[3] = {eye.axis, u, w};
  for (size_t r = 0; r < 3; ++r) {
    float best = -1e30f;
    for (uint32_t v = 0; v < o.rest.size(); ++v) {
      const float d = glm::dot(o.rest[v] - eye.centre, dirs[r]);
      if (d > best) {
        best = d;
        eye.ref[r] = v;
      }
    }
  }
  // The centre and the axis as the reference vertices see them.
  const glm::vec3& a = o.rest[eye.ref[0]];
  const glm::mat3 to_ref = glm::transpose(frameOf(a, o.rest[eye.ref[1]], o.rest[eye.ref[2]]));
  eye.centre = to_ref * (eye.centre - a);
  eye.axis = to_ref * eye.axis;
  return eye;
}

bool isLid(face::ObjectKind k) {
  return k == face::ObjectKind::lid_upper_l || k == face::ObjectKind::lid_upper_r ||
         k == face::ObjectKind::lid_lower_l || k == face::ObjectKind::lid_lower_r;
}

// The eye's centre and axis where the pose has moved it (rigidly, with the head and its gaze),
// into the eye program.
void setEye(const Renderer::Gl::Program& p, const Renderer::Gl::Eye& eye,
            const std::vector<glm::vec3>& positions) {
  const glm::vec3& a = positions[eye.ref[0]];
  const glm::mat3 frame = frameOf(a, positions[eye.ref[1]], positions[eye.ref[2]]);
  const glm::vec3 centre = a + frame * eye.centre;
  const glm::vec3 axis = glm::normalize(frame * eye.axis);
  glUniform3fv(p.eye_centre, 1, glm::value_ptr(centre));
  glUniform1f(p.eye_radius, eye.radius);
  glUniform3fv(p.eye_axis, 1, glm::value_ptr(axis));
  glUniform2f(p.eye_angles, eye.iris, eye.pupil);
  glUniform3fv(p.iris_color, 1, glm::value_ptr(eye.iris_color));
  glUniform3fv(p.pupil_color, 1, glm::value_ptr(eye.pupil_color));
  glUniform3fv(p.color, 1, glm::value_ptr(eye.white_color));
}

}  // namespace

base::Result<std::unique_ptr<Renderer>> Renderer::create(const face::Face& face,
                                                         const face::Rig& rig,
                                                         const RenderOptions& options) {
  std::unique_ptr<Renderer> r(new Renderer());
  r->options_ = options;
  r->gl_ = std::make_unique<Gl>();
  Gl& g = *r->gl_;
  const std::pair<Gl::Program*, const char*> programs[] = {
      {&g.outline, "#define OUTLINE\n"},
      {&g.cel, ""},
      {&g.textured, "#define TEXTURED\n"},
      {&g.gloss, "#define GLOSS\n"},
      {&g.eye, "#define GLOSS\n#define EYE\n"}};
  for (const auto& [into, defines] : programs) {
    auto p = program(kCelVertGlsl, kCelFragGlsl, defines);
    if (!p) return p.error();
    *into = p.value();
  }

  // The images the materials use, decoded once (stb_image: PNG, JPEG).
  g.textures.assign(face.images.size(), 0);
  for (const face::Material& mat : face.materials) {
    if (mat.image < 0 || g.textures[static_cast<size_t>(mat.image)] != 0) continue;
    const face::Image& img = face.images[static_cast<size_t>(mat.image)];
    auto decoded = decodeImage(img.bytes);
    if (!decoded) {
      return base::plainError("image '" + img.name + "' of material '" + mat.name +
                              "' cannot be decoded: " + decoded.error().message);
    }
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, decoded.value().width, decoded.value().height, 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, decoded.value().rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    g.textures[static_cast<size_t>(mat.image)] = t;
  }

  // The framebuffers: colour and depth (multisampled for MSAA); the resolved picture (MSAA), or
  // the filtered one's texture (the post pass, for a window).
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  g.aa = options.antialiasing;
  g.samples = std::clamp(options.samples, 2, std::max(2, static_cast<int>(max_samples)));
  if (g.aa == AntiAliasing::msaa && max_samples < 2) g.aa = AntiAliasing::post;
  glGenFramebuffers(1, &g.fbo);
  glGenFramebuffers(1, &g.resolved);
  glGenRenderbuffers(1, &g.color);
  glGenTextures(1, &g.color_texture);
  glGenRenderbuffers(1, &g.depth);
  glGenRenderbuffers(1, &g.resolved_color);
  glBindTexture(GL_TEXTURE_2D, g.color_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  g.allocate(options.width, options.height);
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return base::plainError("the offscreen framebuffer is incomplete");
  }
  if (g.aa != AntiAliasing::none) {
    glBindFramebuffer(GL_FRAMEBUFFER, g.resolved);
    if (g.aa == AntiAliasing::post) {
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.color_texture,
                             0);
    } else {
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                g.resolved_color);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return base::plainError("the resolve framebuffer is incomplete");
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  glm::vec3 lo(1e30f), hi(-1e30f);
  for (size_t oi = 0; oi < rig.objects.size(); ++oi) {
    const face::ObjectRig& o = rig.objects[oi];
    const face::Object& obj = face.objects[oi];
    if (obj.kind != face::ObjectKind::mouth_cavity) {
      for (const glm::vec3& p : o.rest) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
    Gl::Mesh m;
    m.vertices = o.rest.size();
    m.outline = obj.kind != face::ObjectKind::mouth_cavity &&
                obj.kind != face::ObjectKind::teeth_upper &&
                obj.kind != face::ObjectKind::teeth_lower && obj.kind != face::ObjectKind::tongue &&
                !isLid(obj.kind);
    m.gloss = obj.kind == face::ObjectKind::eyeball_l || obj.kind == face::ObjectKind::eyeball_r;
    glGenVertexArrays(1, &m.vao);
    glBindVertexArray(m.vao);
    m.positions = vec3Attribute(0, o.rest);
    m.normals = vec3Attribute(1, o.rest_normals);
    // Texture coordinates in rig order (zeros where the mesh has none).
    std::vector<glm::vec2> uvs(o.rest.size(), glm::vec2(0.0f));
    if (!obj.uvs.empty()) {
      for (size_t i = 0; i < uvs.size(); ++i)
        uvs[i] = obj.uvs[o.source[i]];
    }
    glGenBuffers(1, &m.uvs);
    glBindBuffer(GL_ARRAY_BUFFER, m.uvs);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(uvs.size() * sizeof(glm::vec2)),
                 uvs.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(2);
    glGenBuffers(1, &m.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(o.indices.size() * sizeof(uint32_t)), o.indices.data(),
                 GL_STATIC_DRAW);
    for (const face::Submesh& s : obj.submeshes) {
      glm::vec3 color(0.8f);
      GLuint texture = 0;
      if (s.material >= 0) {
        const face::Material& mat = face.materials[static_cast<size_t>(s.material)];
        color = glm::vec3(mat.base_color);
        if (mat.image >= 0 && !obj.uvs.empty())
          texture = g.textures[static_cast<size_t>(mat.image)];
      }
      m.parts.push_back({s.first_index, s.index_count, color, texture});
    }
    if (m.gloss) m.eye = eyeOf(face, obj, o);
    g.meshes.push_back(m);
  }
  glBindVertexArray(0);
  for (const bool skin : {false, true}) {
    for (size_t i = 0; i < face.objects.size(); ++i) {
      if ((face.objects[i].kind == face::ObjectKind::skin) == skin) g.order.push_back(i);
    }
  }

  g.centre = 0.5f * (lo + hi);
  g.radius = 0.5f * glm::length(hi - lo);

  g.light = glm::normalize(glm::vec3(-0.35f, 0.55f, 1.0f));
  r->setView(View{options.yaw, 0.0f, 1.0f});
  return r;
}

void Renderer::setView(const View& view) {
  // The camera frames the face's bounds (30° field of view), turned by yaw and raised by pitch.
  Gl& g = *gl_;
  const float aspect = static_cast<float>(options_.width) / static_cast<float>(options_.height);
  const float fov = glm::radians(30.0f);
  const float fit = std::max(1.0f, 1.0f / aspect);
  const float distance = 0.82f * g.radius * fit / std::tan(fov / 2) / std::max(view.zoom, 0.05f);
  const float pitch = std::clamp(view.pitch, -1.4f, 1.4f);
  g.camera = g.centre + distance * glm::vec3(std::sin(view.yaw) * std::cos(pitch), std::sin(pitch),
                                             std::cos(view.yaw) * std::cos(pitch));
  g.view_proj = glm::perspective(fov, aspect, distance * 0.1f, distance + g.radius * 4.0f) *
                glm::lookAt(g.camera, g.centre, glm::vec3(0, 1, 0));
  view_ = view;
}

void Renderer::resize(int width, int height) {
  if (width == options_.width && height == options_.height) return;
  options_.width = std::max(width, 1);
  options_.height = std::max(height, 1);
  gl_->allocate(options_.width, options_.height);
  setView(view_);
}

Renderer::~Renderer() {
  if (!gl_) return;
  for (Gl::Mesh& m : gl_->meshes) {
    glDeleteBuffers(1, &m.positions);
    glDeleteBuffers(1, &m.normals);
    glDeleteBuffers(1, &m.uvs);
    glDeleteBuffers(1, &m.indices);
    glDeleteVertexArrays(1, &m.vao);
  }
  for (GLuint t : gl_->textures)
    if (t != 0) glDeleteTextures(1, &t);
  glDeleteRenderbuffers(1, &gl_->color);
  glDeleteTextures(1, &gl_->color_texture);
  glDeleteRenderbuffers(1, &gl_->depth);
  glDeleteRenderbuffers(1, &gl_->resolved_color);
  glDeleteFramebuffers(1, &gl_->fbo);
  glDeleteFramebuffers(1, &gl_->resolved);
  for (Gl::Program* p : {&gl_->outline, &gl_->cel, &gl_->textured, &gl_->gloss, &gl_->eye})
    glDeleteProgram(p->id);
}

void Renderer::draw(const face::Pose& pose) {
  Gl& g = *gl_;
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  glViewport(0, 0, options_.width, options_.height);
  glClearColor(options_.background.r, options_.background.g, options_.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glActiveTexture(GL_TEXTURE0);
  const float bands = static_cast<float>(std::max(1, options_.bands));
  const Gl::Program* current = nullptr;
  // Each program's per-frame uniforms, set as it comes into use.
  auto use = [&](const Gl::Program& p) {
    if (current == &p) return;
    current = &p;
    glUseProgram(p.id);
    glUniformMatrix4fv(p.view_proj, 1, GL_FALSE, glm::value_ptr(g.view_proj));
    glUniform3fv(p.light, 1, glm::value_ptr(g.light));
    glUniform3fv(p.camera, 1, glm::value_ptr(g.camera));
    glUniform1f(p.bands, bands);
    glUniform1i(p.tex, 0);
    glUniform2f(p.viewport, static_cast<float>(options_.width),
                static_cast<float>(options_.height));
    glUniform1f(p.outline, options_.outline * static_cast<float>(options_.height) / 480.0f);
  };
  auto drawPart = [](const Gl::Part& p) {
    glDrawElements(
        GL_TRIANGLES, static_cast<GLsizei>(p.count), GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(static_cast<uintptr_t>(p.first) * sizeof(uint32_t)));
  };
  assert(pose.positions.size() == g.meshes.size() && pose.normals.size() == g.meshes.size() &&
         "Renderer::draw: the pose is not sized for this renderer's face (use face::restPose)");
  for (size_t i = 0; i < g.meshes.size(); ++i) {
    Gl::Mesh& m = g.meshes[i];
    assert(pose.positions[i].size() == m.vertices && pose.normals[i].size() == m.vertices &&
           "Renderer::draw: a mesh of the pose has the wrong vertex count");
    rewrite(m.positions, pose.positions[i].data(), m.vertices);
    rewrite(m.normals, pose.normals[i].data(), m.vertices);
  }
  // The faces first, so that most of the outline hull behind them fails the depth test before it
  // is shaded.
  glCullFace(GL_BACK);
  for (const size_t i : g.order) {
    const Gl::Mesh& m = g.meshes[i];
    glBindVertexArray(m.vao);
    if (m.eye) {
      // The whole ball in one program: white, iris and pupil are the shader's.
      use(g.eye);
      setEye(g.eye, *m.eye, pose.positions[i]);
      for (const Gl::Part& p : m.parts)
        drawPart(p);
      continue;
    }
    for (const Gl::Part& p : m.parts) {
      const Gl::Program& prog = m.gloss ? g.gloss : p.texture != 0 ? g.textured : g.cel;
      use(prog);
      glUniform3fv(prog.color, 1, glm::value_ptr(p.color));
      if (p.texture != 0) glBindTexture(GL_TEXTURE_2D, p.texture);
      drawPart(p);
    }
  }
  // Outlines: the back faces pushed out along the normals, in a flat dark colour.
  if (options_.outline > 0) {
    glCullFace(GL_FRONT);
    use(g.outline);
    glUniform3f(g.outline.color, 0.12f, 0.08f, 0.07f);
    for (const Gl::Mesh& m : g.meshes) {
      if (!m.outline) continue;
      glBindVertexArray(m.vao);
      for (const Gl::Part& p : m.parts)
        drawPart(p);
    }
    glCullFace(GL_BACK);
  }
  if (g.aa == AntiAliasing::msaa) {
    // The multisampled drawing resolved: what readback and present() use.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.resolved);
    glBlitFramebuffer(0, 0, options_.width, options_.height, 0, 0, options_.width, options_.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

AntiAliasing Renderer::antialiasing() const {
  return gl_->aa;
}

void Renderer::finish() const {
  glFinish();
}

glm::vec2 Renderer::project(const glm::vec3& point, bool* visible) const {
  const glm::vec4 c = gl_->view_proj * glm::vec4(point, 1.0f);
  if (visible != nullptr) *visible = c.w > 0;
  const glm::vec2 ndc = c.w != 0 ? glm::vec2(c) / c.w : glm::vec2(0.0f);
  return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(options_.width),
          (0.5f - ndc.y * 0.5f) * static_cast<float>(options_.height)};
}

namespace {

// The picture as GL reads it, bottom row first, into `into`.
void readBack(const Renderer::Gl& g, int w, int h, std::vector<uint8_t>& into) {
  into.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  glBindFramebuffer(GL_FRAMEBUFFER, g.picture());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, into.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace

void finishPicture(std::vector<uint8_t>& picture, int width, int height, AntiAliasing aa,
                   std::vector<uint8_t>& scratch) {
  if (aa == AntiAliasing::post) antialias(picture, width, height, scratch);
  // GL's rows run bottom up.
  const auto row = static_cast<ptrdiff_t>(width) * 3;
  for (ptrdiff_t top = 0, bottom = height - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(picture.begin() + top * row, picture.begin() + (top + 1) * row,
                     picture.begin() + bottom * row);
}

void Renderer::present(int left, int width, int height) const {
  Gl& g = *gl_;
  if (g.aa == AntiAliasing::post) {
    // The filtered picture into a texture, shown from there.
    readBack(g, options_.width, options_.height, g.raw);
    antialias(g.raw, options_.width, options_.height, g.scratch);
    glBindTexture(GL_TEXTURE_2D, g.color_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, options_.width, options_.height, GL_RGB,
                    GL_UNSIGNED_BYTE, g.raw.data());
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.aa == AntiAliasing::none ? g.fbo : g.resolved);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, options_.width, options_.height, left, 0, left + width, height,
                    GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<uint8_t> Renderer::pixels() const {
  std::vector<uint8_t> rgb;
  readPixels(rgb);
  return rgb;
}

void Renderer::readPixels(std::vector<uint8_t>& rgb) const {
  readRaw(rgb);
  finishPicture(rgb, options_.width, options_.height, antialiasing(), gl_->scratch);
}

void Renderer::readRaw(std::vector<uint8_t>& raw) const {
  readBack(*gl_, options_.width, options_.height, raw);
}

}  // namespace toon::render
