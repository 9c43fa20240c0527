// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/app/editor.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "toon/base/bounded_file.h"
#include "toon/base/text_reader.h"
#include "toon/face/gltf_io.h"
#include "toon/fap/expression_lines.h"

namespace toon::app {

base::Result<Editor> Editor::open(const std::string& face_path, const std::string& sets_folder) {
  Editor e;
  auto scene = loadScene(face_path, sets_folder);
  if (!scene) return scene.error();
  e.scene_ = std::move(scene.value());
  e.original_ = e.scene_.face;
  // Objects with at least one FAP's feature point.
  for (size_t o = 0; o < e.scene_.face.objects.size(); ++o) {
    if (!e.slidersOf(static_cast<int>(o)).empty())
      e.editable_objects_.push_back(static_cast<int>(o));
  }
  e.doc_.animation.duration = 2.0;
  e.saved_expression_ = e.saved_animation_ = e.saved_face_ = e.doc_;
  return e;
}

std::vector<FapSlider> Editor::slidersOf(int object) const {
  std::vector<FapSlider> out;
  for (const fap::FapInfo& info : fap::fapTable()) {
    if (info.motion == fap::Motion::high_level) continue;
    const auto index = fap::featurePointIndex(info.point);
    if (!index || scene_.face.point_object[static_cast<size_t>(*index)] != object) continue;
    FapSlider s{info.fap, 0, 0};
    // Sensible ranges: a translation up to most of its unit distance, a rotation to ±0.5 rad.
    const int32_t reach = info.motion == fap::Motion::rotation ? 50000 : 1000;
    s.hi = std::min(reach, info.limit);
    s.lo = info.direction == fap::Direction::unidirectional ? 0 : -s.hi;
    out.push_back(s);
  }
  return out;
}

void Editor::checkpoint() {
  if (!undo_.empty() && undo_.back() == doc_) return;
  undo_.push_back(doc_);
  if (undo_.size() > 500) undo_.erase(undo_.begin());
  redo_.clear();
}

bool Editor::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(doc_);
  const EditorSnapshot s = undo_.back();
  undo_.pop_back();
  restore(s);
  return true;
}

bool Editor::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(doc_);
  const EditorSnapshot s = redo_.back();
  redo_.pop_back();
  restore(s);
  return true;
}

void Editor::restore(const EditorSnapshot& s) {
  const bool face_changed = s.moves != doc_.moves;
  doc_ = s;
  // A face that was built once builds again; nothing to report.
  if (face_changed) (void)rebuildFace();
}

std::vector<std::string> Editor::unsaved() const {
  std::vector<std::string> out;
  if (doc_.expression != saved_expression_.expression) out.emplace_back("expression");
  if (doc_.animation != saved_animation_.animation) out.emplace_back("animation");
  if (doc_.moves != saved_face_.moves || proposed_) out.emplace_back("face");
  return out;
}

void Editor::setFap(fap::Fap fap, int32_t value) {
  fap::setValue(doc_.expression, fap, value);
}

base::Status Editor::applyLibrary(const std::string& name, float weight, bool blend) {
  const fap::Frame* entry = nullptr;
  if (auto v = fap::visemeByName(name)) entry = &scene_.sets.visemes[static_cast<size_t>(*v)];
  if (auto x = fap::expressionByName(name)) entry = &scene_.sets.emotions[static_cast<size_t>(*x)];
  if (entry == nullptr)
    return base::plainError("'" + name + "' is neither a viseme nor an expression");
  checkpoint();
  for (size_t f = 2; f < fap::kFapCount; ++f) {
    const double v = static_cast<double>(weight) * entry->values[f];
    doc_.expression.values[f] =
        static_cast<int32_t>(std::lround(blend ? doc_.expression.values[f] + v : v));
    doc_.expression.mask.set(f);
  }
  return base::Ok{};
}

void Editor::resetExpression() {
  checkpoint();
  doc_.expression = fap::Frame{};
}

glm::vec3 Editor::pointOffset(fap::FeaturePointId point) const {
  for (const face::PointMove& m : doc_.moves) {
    if (m.point == point) return m.offset;
  }
  return glm::vec3(0.0f);
}

base::Status Editor::movePoint(fap::FeaturePointId point, glm::vec3 offset) {
  const auto index = fap::featurePointIndex(point);
  if (!index || !original_.points.present[static_cast<size_t>(*index)]) {
    return base::plainError("the face has no feature point " + fap::featurePointName(point));
  }
  auto it = std::find_if(doc_.moves.begin(), doc_.moves.end(),
                         [&](const face::PointMove& m) { return m.point == point; });
  if (it == doc_.moves.end()) {
    doc_.moves.push_back({point, offset});
  } else {
    it->offset = offset;
  }
  return rebuildFace();
}

base::Status Editor::proposePoints() {
  if (!template_) return base::plainError("no point layout to propose points from");
  std::vector<face::PointHint> hints;
  for (fap::FeaturePointId id : face::kFitAnchors) {
    if (face::hasPoint(scene_.face, id))
      hints.push_back({id, face::pointPosition(scene_.face, id)});
  }
  auto fitted = face::fittedFace(scene_.face, *template_, hints);
  if (!fitted) return fitted.error();
  auto rig = face::buildRig(fitted.value());
  if (!rig) return rig.error();
  original_ = std::move(fitted.value());
  doc_.moves.clear();
  undo_.clear();
  redo_.clear();
  proposed_ = true;
  return rebuildFace();
}

base::Status Editor::rebuildFace() {
  auto edited = face::editedFace(original_, doc_.moves);
  if (!edited) return edited.error();
  auto rig = face::buildRig(edited.value());
  if (!rig) return rig.error();
  scene_.face = std::move(edited.value());
  scene_.rig = std::move(rig.value());
  ++face_version_;
  return base::Ok{};
}

void Editor::addKey(double t) {
  checkpoint();
  t = std::clamp(t, 0.0, 1.0);
  auto& keys = doc_.animation.keys;
  auto it = std::find_if(keys.begin(), keys.end(),
                         [&](const anim::Key& k) { return std::abs(k.t - t) < 1e-9; });
  if (it != keys.end()) {
    it->frame = doc_.expression;
    it->source.clear();
    return;
  }
  anim::Key key{t, doc_.expression, ""};
  for (size_t f = 0; f < fap::kFapCount; ++f)
    key.frame.mask.set(f);
  keys.insert(std::upper_bound(keys.begin(), keys.end(), t,
                               [](double x, const anim::Key& k) { return x < k.t; }),
              key);
}

void Editor::moveKey(size_t key, double t) {
  auto& keys = doc_.animation.keys;
  if (key >= keys.size()) return;
  // Keys keep their order: a key moves only between its neighbours.
  const double lo = key == 0 ? 0.0 : keys[key - 1].t + 1e-4;
  const double hi = key + 1 == keys.size() ? 1.0 : keys[key + 1].t - 1e-4;
  keys[key].t = std::clamp(t, lo, hi);
}

void Editor::deleteKey(size_t key) {
  if (key >= doc_.animation.keys.size()) return;
  checkpoint();
  doc_.animation.keys.erase(doc_.animation.keys.begin() + static_cast<ptrdiff_t>(key));
}

void Editor::setDuration(double seconds) {
  checkpoint();
  doc_.animation.duration = std::clamp(seconds, 0.01, 3600.0);
}

void Editor::setInterpolation(anim::Interpolation interpolation) {
  checkpoint();
  doc_.animation.interpolation = interpolation;
}

base::Status Editor::saveExpression(const std::string& path, const std::string& label) {
  fap::ExpressionLine line{doc_.expression, label};
  for (size_t f = 0; f < fap::kFapCount; ++f)
    line.frame.mask.set(f);
  if (base::Status s = fap::writeExpressionLines(path, {line}); !s) return s;
  saved_expression_.expression = doc_.expression;
  return base::Ok{};
}

base::Status Editor::loadExpression(const std::string& ref) {
  const auto [file, label] = fap::parseExpressionRef(ref);
  auto lines = fap::readExpressionLines(file);
  if (!lines) return lines.error();
  const fap::ExpressionLine* l = fap::findExpression(lines.value(), label);
  if (l == nullptr) return base::Error{file, 0, 0, "no expression labelled '" + label + "'"};
  checkpoint();
  doc_.expression = l->frame;
  saved_expression_.expression = doc_.expression;
  return base::Ok{};
}

base::Status Editor::saveAnimation(const std::string& path) {
  if (doc_.animation.keys.empty()) return base::Error{path, 0, 0, "the animation has no keys"};
  if (base::Status s = anim::writeAnimation(path, doc_.animation); !s) return s;
  saved_animation_.animation = doc_.animation;
  return base::Ok{};
}

base::Status Editor::loadAnimation(const std::string& path) {
  auto a = anim::readAnimation(path);
  if (!a) return a.error();
  checkpoint();
  doc_.animation = a.value();
  saved_animation_.animation = doc_.animation;
  return base::Ok{};
}

base::Status Editor::saveFace(const std::string& path) {
  if (base::Status s = face::saveFace(path, scene_.face); !s) return s;
  saved_face_.moves = doc_.moves;
  proposed_ = false;
  return base::Ok{};
}

// ---- scripts ----

base::Result<EditorScript> EditorScript::read(const std::string& path) {
  // A script is a few hundred lines; a folder, a FIFO or /dev/zero is refused at once.
  const base::Result<std::string> text = base::readFileBounded(path, size_t{1} << 20);
  if (!text) return text.error();
  EditorScript s;
  s.path_ = path;
  base::text::LineSource lines(text.value(), path);
  while (const std::optional<std::string_view> line = lines.next())
    s.lines_.emplace_back(*line);
  if (lines.error()) return *lines.error();
  return s;
}

namespace {

// One line of an editor script split into its command and arguments, with what every command
// needs to read them and to fail at the right column.
struct ScriptLine {
  std::string path;
  int number = 0;
  std::string line;
  std::string command;
  std::vector<std::string> args;
  std::vector<int> columns;

  base::Status fail(const std::string& what, size_t arg = 0) const {
    return base::Error{path, number, arg < columns.size() ? columns[arg] : 1, what};
  }
  base::Status ok() const { return base::Ok{}; }
  std::optional<double> numberAt(size_t i) const {
    if (i >= args.size()) return std::nullopt;
    return base::text::parseNumber(args[i]);
  }
  bool need(size_t n) const { return args.size() == n; }
  base::Status wrap(base::Status s) const {
    if (s) return s;
    return fail(s.error().text());
  }
};

// The FAP tab's commands: object, fap, apply, blend, reset, save-expression, load-expression.
std::optional<base::Status> fapCommand(const ScriptLine& l, Editor& e, EditorView& view) {
  if (l.command == "object" && l.need(1)) {
    const face::ObjectKind kind = face::objectKindByName(l.args[0]);
    for (int o : e.editableObjects()) {
      if (e.scene().face.objects[static_cast<size_t>(o)].kind == kind &&
          kind != face::ObjectKind::extra) {
        view.object = o;
        view.tab = 0;
        return l.ok();
      }
    }
    return l.fail("no editable object '" + l.args[0] + "' on this face", 0);
  }
  if (l.command == "fap" && l.need(2)) {
    const auto f = fap::fapByName(l.args[0]);
    const auto v = l.numberAt(1);
    if (!f) return l.fail("no FAP named '" + l.args[0] + "'", 0);
    if (!v) return l.fail("expected a value", 1);
    e.checkpoint();
    e.setFap(*f, static_cast<int32_t>(std::lround(*v)));
    return l.ok();
  }
  if ((l.command == "apply" || l.command == "blend") && (l.need(1) || l.need(2))) {
    const double w = l.args.size() == 2 ? l.numberAt(1).value_or(-1) : 1.0;
    if (w < 0 || w > 2) return l.fail("expected a weight 0..2", 1);
    return l.wrap(e.applyLibrary(l.args[0], static_cast<float>(w), l.command == "blend"));
  }
  if (l.command == "reset" && l.need(0)) {
    e.resetExpression();
    return l.ok();
  }
  if (l.command == "save-expression" && (l.need(1) || l.need(2))) {
    return l.wrap(e.saveExpression(l.args[0], l.args.size() == 2 ? l.args[1] : ""));
  }
  if (l.command == "load-expression" && l.need(1)) return l.wrap(e.loadExpression(l.args[0]));
  return std::nullopt;
}

// The face tab's: move-point, save-face.
std::optional<base::Status> faceCommand(const ScriptLine& l, Editor& e, EditorView& view) {
  if (l.command == "move-point" && l.need(4)) {
    const auto p = fap::featurePointByName(l.args[0]);
    if (!p) return l.fail("no feature point '" + l.args[0] + "'", 0);
    glm::vec3 off;
    for (int k = 0; k < 3; ++k) {
      const auto v = l.numberAt(static_cast<size_t>(k + 1));
      if (!v) return l.fail("expected an offset in metres", static_cast<size_t>(k + 1));
      off[k] = static_cast<float>(*v);
    }
    e.checkpoint();
    view.tab = 1;
    view.point = *fap::featurePointIndex(*p);
    return l.wrap(e.movePoint(*p, off));
  }
  if (l.command == "save-face" && l.need(1)) return l.wrap(e.saveFace(l.args[0]));
  if (l.command == "propose-points" && l.need(0)) {
    view.tab = 1;
    return l.wrap(e.proposePoints());
  }
  return std::nullopt;
}

// The animation tab's: key, move-key, delete-key, duration, interpolation, time, save-animation,
// load-animation, render-video.
std::optional<base::Status> animationCommand(const ScriptLine& l, Editor& e, EditorView& view) {
  if (l.command == "key" && l.need(1)) {
    const auto v = l.numberAt(0);
    if (!v || *v < 0 || *v > 1) return l.fail("expected a fractional time 0..1", 0);
    view.tab = 2;
    e.addKey(*v);
    return l.ok();
  }
  if (l.command == "move-key" && l.need(2)) {
    const auto k = l.numberAt(0), v = l.numberAt(1);
    if (!k || *k < 0 || *k >= static_cast<double>(e.animation().keys.size()))
      return l.fail("no such key", 0);
    if (!v) return l.fail("expected a fractional time", 1);
    e.checkpoint();
    e.moveKey(static_cast<size_t>(*k), *v);
    return l.ok();
  }
  if (l.command == "delete-key" && l.need(1)) {
    const auto k = l.numberAt(0);
    if (!k || *k < 0 || *k >= static_cast<double>(e.animation().keys.size()))
      return l.fail("no such key", 0);
    e.deleteKey(static_cast<size_t>(*k));
    return l.ok();
  }
  if (l.command == "duration" && l.need(1)) {
    const auto v = l.numberAt(0);
    if (!v || *v <= 0) return l.fail("expected seconds above 0", 0);
    e.setDuration(*v);
    return l.ok();
  }
  if (l.command == "interpolation" && l.need(1)) {
    if (l.args[0] != "linear" && l.args[0] != "smooth")
      return l.fail("expected linear or smooth", 0);
    e.setInterpolation(l.args[0] == "linear" ? anim::Interpolation::linear
                                             : anim::Interpolation::smooth);
    return l.ok();
  }
  if (l.command == "time" && l.need(1)) {
    const auto v = l.numberAt(0);
    if (!v || *v < 0 || *v > 1) return l.fail("expected a fractional time 0..1", 0);
    view.time = *v;
    view.tab = 2;
    return l.ok();
  }
  if (l.command == "save-animation" && l.need(1)) return l.wrap(e.saveAnimation(l.args[0]));
  if (l.command == "load-animation" && l.need(1)) return l.wrap(e.loadAnimation(l.args[0]));
  if (l.command == "render-video" && l.need(1)) {
    if (e.animation().keys.empty()) return l.fail("the animation has no keys");
    view.render_video = l.args[0];
    return l.ok();
  }
  return std::nullopt;
}

// The session's: tab, undo, redo, screenshot, quit, quit!.
std::optional<base::Status> sessionCommand(
    const ScriptLine& l, Editor& e, EditorView& view, bool& quit,
    const std::function<void(const std::string&)>& screenshot) {
  if (l.command == "tab" && l.need(1)) {
    const std::string& n = l.args[0];
    view.tab = n == "fap" ? 0 : n == "face" ? 1 : n == "animation" ? 2 : -1;
    if (view.tab < 0) return l.fail("expected fap, face or animation", 0);
    return l.ok();
  }
  if (l.command == "undo" && l.need(0)) {
    if (!e.undo()) return l.fail("nothing to undo");
    return l.ok();
  }
  if (l.command == "redo" && l.need(0)) {
    if (!e.redo()) return l.fail("nothing to redo");
    return l.ok();
  }
  if (l.command == "screenshot" && l.need(1)) {
    screenshot(l.args[0]);
    return l.ok();
  }
  if (l.command == "quit" && l.need(0)) {
    const std::vector<std::string> left = e.unsaved();
    if (!left.empty()) {
      std::string list;
      for (const std::string& s : left)
        list += (list.empty() ? "" : ", ") + s;
      return l.fail("unsaved changes (" + list + "): save them, or end with quit!");
    }
    quit = true;
    return l.ok();
  }
  if (l.command == "quit!" && l.need(0)) {
    quit = true;
    return l.ok();
  }
  return std::nullopt;
}

}  // namespace

base::Status EditorScript::step(Editor& e, EditorView& view, bool& quit,
                                const std::function<void(const std::string&)>& screenshot) {
  ScriptLine l;
  l.path = path_;
  l.number = static_cast<int>(next_) + 1;
  l.line = lines_[next_++];
  if (base::text::isEmptyOrComment(l.line)) return base::Ok{};
  base::text::Tokens t(l.line);
  l.command = std::string(t.next());
  for (std::string_view a = t.next(); !a.empty(); a = t.next()) {
    l.args.emplace_back(a);
    l.columns.push_back(t.column());
  }
  if (auto done = fapCommand(l, e, view)) return *done;
  if (auto done = faceCommand(l, e, view)) return *done;
  if (auto done = animationCommand(l, e, view)) return *done;
  if (auto done = sessionCommand(l, e, view, quit, screenshot)) return *done;
  return l.fail("unknown command or wrong arguments: '" + l.line + "' (docs/editor.md lists them)");
}

}  // namespace toon::app
