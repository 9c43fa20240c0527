// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's window: the face on the right, Dear ImGui panels on the left (render owns the
// backends; this file only builds widgets).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "toon/app/editor_window.h"
#include "toon/app/player.h"
#include "toon/app/take.h"
#include "toon/face/deform.h"
#include "toon/render/ui_backend.h"
#include "toon/render/window.h"

namespace toon::app {
namespace {

constexpr int kPanel = 400;  // the side panel's width in pixels

// A section heading (Debian's Dear ImGui 1.86 has no SeparatorText).
void heading(const char* text) {
  ImGui::Separator();
  ImGui::TextDisabled("%s", text);
}

struct Ui {
  Ui(Editor& editor, EditorView& v) : e(editor), view(v) {}
  Editor& e;
  EditorView& view;
  std::string status;
  std::string expression_path = "expression.expr", expression_label = "mine";
  std::string animation_path = "animation.anim", video_path = "animation.mp4";
  std::string face_path = "face.glb";
  std::string library = "aa";
  float weight = 1.0f;
  bool ask_quit = false;

  void say(const base::Status& s, const std::string& done) { status = s ? done : s.error().text(); }

  void fapPanel() {
    ImGui::TextWrapped("Facial objects: press one to edit its FAPs.");
    for (int o : e.editableObjects()) {
      const std::string& name = e.scene().face.objects[static_cast<size_t>(o)].name;
      if (o == view.object) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.45f, 0.65f, 0.95f, 1));
      if (ImGui::Button(name.c_str())) view.object = o;
      if (o == view.object) ImGui::PopStyleColor();
      ImGui::SameLine();
      if (ImGui::GetContentRegionAvail().x < 90) ImGui::NewLine();
    }
    ImGui::NewLine();
    if (view.object >= 0) {
      heading("FAPs");
      for (const FapSlider& s : e.slidersOf(view.object)) {
        int v = fap::value(e.expression(), s.fap);
        const fap::FapInfo& info = fap::fapInfo(s.fap);
        if (ImGui::SliderInt(std::string(info.name).c_str(), &v, s.lo, s.hi)) e.setFap(s.fap, v);
        if (ImGui::IsItemActivated()) e.checkpoint();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(info.description).c_str());
      }
    }
    heading("Libraries");
    if (ImGui::BeginCombo("entry", library.c_str())) {
      for (const fap::VisemeInfo& v : fap::visemeTable())
        if (ImGui::Selectable(std::string(v.name).c_str())) library = v.name;
      for (const fap::ExpressionInfo& x : fap::expressionTable())
        if (ImGui::Selectable(std::string(x.name).c_str())) library = x.name;
      ImGui::EndCombo();
    }
    ImGui::SliderFloat("weight", &weight, 0.0f, 1.5f);
    if (ImGui::Button("Apply")) say(e.applyLibrary(library, weight, false), "applied " + library);
    ImGui::SameLine();
    if (ImGui::Button("Blend in")) say(e.applyLibrary(library, weight, true), "blended " + library);
    ImGui::SameLine();
    if (ImGui::Button("Reset")) e.resetExpression();
    heading("Expression file (68-value line)");
    ImGui::InputText("path##expr", &expression_path);
    ImGui::InputText("label", &expression_label);
    if (ImGui::Button("Save expression"))
      say(e.saveExpression(expression_path, expression_label), "saved " + expression_path);
    ImGui::SameLine();
    if (ImGui::Button("Load expression"))
      say(e.loadExpression(expression_path), "loaded " + expression_path);
  }

  void facePanel() {
    const face::Face& f = e.scene().face;
    ImGui::TextWrapped("Click a feature point on the face (or choose it), then move it.");
    const std::string current =
        view.point >= 0 ? fap::featurePointName(fap::featurePointAt(view.point)) : "(none)";
    if (ImGui::BeginCombo("point", current.c_str())) {
      for (int i = 0; i < fap::kFeaturePointCount; ++i) {
        if (!f.points.present[static_cast<size_t>(i)]) continue;
        if (ImGui::Selectable(fap::featurePointName(fap::featurePointAt(i)).c_str(),
                              i == view.point))
          view.point = i;
      }
      ImGui::EndCombo();
    }
    if (view.point >= 0) {
      const fap::FeaturePointId id = fap::featurePointAt(view.point);
      glm::vec3 mm = e.pointOffset(id) * 1000.0f;
      if (ImGui::SliderFloat3("offset (mm)", &mm.x, -15.0f, 15.0f, "%.1f"))
        say(e.movePoint(id, mm / 1000.0f), "moved " + fap::featurePointName(id));
      if (ImGui::IsItemActivated()) e.checkpoint();
    }
    if (e.canPropose()) {
      heading("Proposal (face fit)");
      ImGui::TextWrapped(
          "Place the pupils (3.5, 3.6), the nose tip (9.3) and the lip corners (8.3, 8.4), then "
          "propose the other points from them; move any that are off.");
      if (ImGui::Button("Propose the other points"))
        say(e.proposePoints(), "proposed the other 79 points from the five anchors");
    }
    const fap::FapUnits& u = e.scene().rig.units;
    heading("FAPU (mm)");
    ImGui::Text("IRISD0 %.2f  ES0 %.2f  ENS0 %.2f", u.irisd0 * 1000, u.es0 * 1000, u.ens0 * 1000);
    ImGui::Text("MNS0 %.2f  MW0 %.2f", u.mns0 * 1000, u.mw0 * 1000);
    heading("Save as a new face");
    ImGui::InputText("path##face", &face_path);
    if (ImGui::Button("Save face (glTF)")) say(e.saveFace(face_path), "saved " + face_path);
  }

  void animationPanel() {
    const anim::Animation& a = e.animation();
    float duration = static_cast<float>(a.duration);
    if (ImGui::DragFloat("duration (s)", &duration, 0.05f, 0.05f, 600.0f)) e.setDuration(duration);
    int interpolation = a.interpolation == anim::Interpolation::smooth ? 1 : 0;
    if (ImGui::Combo("interpolation", &interpolation, "linear\0smooth\0"))
      e.setInterpolation(interpolation == 1 ? anim::Interpolation::smooth
                                            : anim::Interpolation::linear);
    float t = static_cast<float>(view.time);
    if (ImGui::SliderFloat("time", &t, 0.0f, 1.0f, "%.3f")) view.time = t;
    if (ImGui::Button(view.playing ? "Pause" : "Play")) view.playing = !view.playing;
    ImGui::SameLine();
    if (ImGui::Button("Add key at time")) e.addKey(view.time);
    heading("Keys (the FAP editor's expression is what a new key holds)");
    for (size_t k = 0; k < a.keys.size(); ++k) {
      ImGui::PushID(static_cast<int>(k));
      float kt = static_cast<float>(a.keys[k].t);
      ImGui::SetNextItemWidth(160);
      if (ImGui::DragFloat("t", &kt, 0.002f, 0.0f, 1.0f, "%.3f")) e.moveKey(k, kt);
      if (ImGui::IsItemActivated()) e.checkpoint();
      ImGui::SameLine();
      if (ImGui::Button("Go")) view.time = a.keys[k].t;
      ImGui::SameLine();
      if (ImGui::Button("Delete")) e.deleteKey(k);
      ImGui::PopID();
    }
    heading("Files");
    ImGui::InputText("path##anim", &animation_path);
    if (ImGui::Button("Save .anim"))
      say(e.saveAnimation(animation_path), "saved " + animation_path);
    ImGui::SameLine();
    if (ImGui::Button("Load .anim"))
      say(e.loadAnimation(animation_path), "loaded " + animation_path);
    ImGui::InputText("video", &video_path);
    if (ImGui::Button("Render video")) view.render_video = video_path;
  }

  // The whole panel; returns true when the user confirmed quitting with unsaved work.
  bool draw(int height) {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(kPanel, static_cast<float>(height)));
    ImGui::Begin("toonface editor", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::Button("Undo")) e.undo();
    ImGui::SameLine();
    if (ImGui::Button("Redo")) e.redo();
    const ImGuiIO& io = ImGui::GetIO();
    // Dear ImGui 1.86's GLFW backend indexes letter keys by their GLFW codes, which are ASCII.
    if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Z')) e.undo();
    if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Y')) e.redo();
    const std::vector<std::string> unsaved = e.unsaved();
    if (!unsaved.empty()) {
      ImGui::SameLine();
      std::string list;
      for (const std::string& s : unsaved)
        list += (list.empty() ? "" : ", ") + s;
      ImGui::TextColored(ImVec4(0.7f, 0.3f, 0.1f, 1), "unsaved: %s", list.c_str());
    }
    if (ImGui::BeginTabBar("editors")) {
      const char* names[] = {"FAP editor", "Face editor", "Animation editor"};
      for (int i = 0; i < 3; ++i) {
        const ImGuiTabItemFlags flags =
            view.tab == i && want_tab_ == i ? ImGuiTabItemFlags_SetSelected : 0;
        if (ImGui::BeginTabItem(names[i], nullptr, flags)) {
          if (want_tab_ < 0 || want_tab_ == i) view.tab = i;
          if (i == 0) fapPanel();
          if (i == 1) facePanel();
          if (i == 2) animationPanel();
          ImGui::EndTabItem();
        }
      }
      want_tab_ = -1;
      ImGui::EndTabBar();
    }
    ImGui::Separator();
    ImGui::TextWrapped("%s", status.c_str());
    ImGui::End();
    bool quit = false;
    if (ask_quit) {
      ImGui::OpenPopup("Unsaved changes");
      ask_quit = false;
    }
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::Text("Some work is not saved. Quit anyway and lose it?");
      if (ImGui::Button("Quit without saving")) quit = true;
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
    return quit;
  }

  int want_tab_ = -1;  // a tab set from outside (a script) to select once
};

// Picking a feature point: a click on the face in the face editor; dragging then moves it in the
// picture's plane (the whole drag one undo step).
void pointWithMouse(Editor& e, const render::Renderer& renderer, Ui& ui, EditorView& view,
                    bool& dragging) {
  const ImGuiIO& io = ImGui::GetIO();
  if (dragging && (!ImGui::IsMouseDown(ImGuiMouseButton_Left) || view.tab != 1)) dragging = false;
  if (dragging && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) && view.point >= 0) {
    const fap::FeaturePointId id = fap::featurePointAt(view.point);
    const auto& q = e.scene().face.points.position[static_cast<size_t>(view.point)];
    const glm::vec3 p(q[0], q[1], q[2]);
    // How a millimetre along x and along y moves the point on screen, inverted.
    const glm::vec2 at = renderer.project(p);
    const glm::vec2 ex = renderer.project(p + glm::vec3(0.001f, 0, 0)) - at;
    const glm::vec2 ey = renderer.project(p + glm::vec3(0, 0.001f, 0)) - at;
    const float det = ex.x * ey.y - ex.y * ey.x;
    if (std::abs(det) > 1e-6f) {
      const glm::vec2 d(io.MouseDelta.x, io.MouseDelta.y);
      const float mx = (d.x * ey.y - d.y * ey.x) / det, my = (ex.x * d.y - ex.y * d.x) / det;
      const glm::vec3 offset = e.pointOffset(id) + glm::vec3(mx, my, 0.0f) * 0.001f;
      ui.say(e.movePoint(id, offset), "moved " + fap::featurePointName(id));
    }
  }
  if (view.tab == 1 && !io.WantCaptureMouse && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const glm::vec2 click(io.MousePos.x - kPanel, io.MousePos.y);
    float best = 14.0f;
    for (int i = 0; i < fap::kFeaturePointCount; ++i) {
      if (!e.scene().face.points.present[static_cast<size_t>(i)]) continue;
      const auto& p = e.scene().face.points.position[static_cast<size_t>(i)];
      bool visible = false;
      const glm::vec2 at = renderer.project(glm::vec3(p[0], p[1], p[2]), &visible);
      if (visible && glm::length(at - click) < best) {
        best = glm::length(at - click);
        view.point = i;
        dragging = true;
      }
    }
    if (dragging) e.checkpoint();  // the whole drag is one undo step
  }
}

// The animation as a take where view.render_video names it (through the one take writer, in the
// window's GL context), the result said in the status line.
base::Status renderVideo(Editor& e, EditorView& view, Ui& ui) {
  Take take;
  take.scene = &e.scene();
  const anim::Animation a = e.animation();
  take.sample = [&a](double at) { return anim::sample(a, at); };
  take.duration = a.duration;
  take.label = "editor";
  take.current_context = true;
  const std::string out = view.render_video;
  view.render_video.clear();
  auto r = writeTake(take, out);
  ui.status = r ? "rendered " + r.value().path : r.error().text();
  if (!r) return r.error();
  return base::Ok{};
}

}  // namespace

base::Status editInWindow(Editor& e, const std::string& script_path) {
  std::optional<EditorScript> script;
  if (!script_path.empty()) {
    auto s = EditorScript::read(script_path);
    if (!s) return s.error();
    script = std::move(s.value());
  }
  auto window = render::Window::create("toonface editor", 1200, 760);
  if (!window) return window.error();
  render::Window& win = *window.value();
  auto overlay = render::UiBackend::create(win);  // sets Dear ImGui up on the window
  if (!overlay) return overlay.error();
  render::RenderOptions options;
  options.width = std::max(win.width() - kPanel, 16);
  options.height = win.height();
  std::unique_ptr<render::Renderer> renderer;
  int face_version = -1;
  EditorView view;
  Ui ui{e, view};
  face::Pose pose;
  auto last = std::chrono::steady_clock::now();
  base::Status status = base::Ok{};
  bool quit = false, quit_after_frame = false, dragging = false;
  while (!quit) {
    win.poll();
    if (!win.isOpen()) {
      if (e.unsaved().empty() || script) break;
      win.cancelClose();
      ui.ask_quit = true;
    }
    if (face_version != e.faceVersion() || !renderer) {
      auto r = render::Renderer::create(e.scene().face, e.scene().rig, options);
      if (!r) return r.error();
      renderer = std::move(r.value());
      renderer->setView(win.view());
      pose = face::restPose(e.scene().rig);
      face_version = e.faceVersion();
    }
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (view.playing && e.animation().duration > 0) {
      view.time += dt / e.animation().duration;
      if (view.time > 1.0) view.time -= 1.0;
    }
    const bool animating = view.tab == 2 && !e.animation().keys.empty();
    const fap::Frame frame = animating
                                 ? anim::sample(e.animation(), view.time * e.animation().duration)
                                 : e.expression();
    face::deform(e.scene().rig, frame, pose);
    renderer->draw(pose);
    const ImGuiIO& io = ImGui::GetIO();
    pointWithMouse(e, *renderer, ui, view, dragging);
    win.blockMouse(io.WantCaptureMouse || view.tab == 1);
    win.show(
        *renderer,
        [&] {
          overlay.value()->beginFrame();
          if (ui.draw(win.height())) quit = true;
          overlay.value()->endFrame();
        },
        kPanel);
    if (!view.render_video.empty()) {
      const base::Status rendered = renderVideo(e, view, ui);
      if (!rendered && script) {
        status = rendered;
        break;
      }
    }
    if (script && !script->done()) {
      const int tab_before = view.tab;
      bool script_quit = false;
      base::Status s = script->step(e, view, script_quit,
                                    [&](const std::string& path) { win.requestScreenshot(path); });
      if (view.tab != tab_before) ui.want_tab_ = view.tab;
      if (!s) {
        status = s.error();
        break;
      }
      if (script_quit) {
        // one more frame so a screenshot asked for just before is taken
        quit_after_frame = true;
      }
    } else if (quit_after_frame) {
      quit = true;
    } else if (script) {
      // The script ran out without a quit: it ends all the same, after one more frame.
      quit_after_frame = true;
    }
    if (!win.lastScreenshot()) {
      // A screenshot that failed ends a script's run (it failed every frame after).
      status = win.lastScreenshot().error();
      break;
    }
  }
  return status;
}

}  // namespace toon::app
