// Tinky's design environment, the part without a screen: the document (a face, the expression
// being made, an animation) and every edit on it — FAP values, the viseme and expression
// libraries, moved feature points, keys — each undoable, with the saves and the "unsaved" state.
// The window (editor_window.cpp) and the --script harness both drive these operations.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "toon/anim/animation.h"
#include "toon/app/scene.h"
#include "toon/face/face_edit.h"
#include "toon/face/face_fit.h"

namespace toon::app {

// What an undo step restores.
struct EditorSnapshot {
  fap::Frame expression;
  anim::Animation animation;
  std::vector<face::PointMove> moves;  // offsets of the moved feature points from the loaded face
  friend bool operator==(const EditorSnapshot&, const EditorSnapshot&) = default;
};

// A FAP's slider: its range on this face.
struct FapSlider {
  fap::Fap fap;
  int32_t lo = 0, hi = 0;
};

class Editor {
 public:
  // Opens a face (with its sets for the libraries).
  static base::Result<Editor> open(const std::string& face_path, const std::string& sets_folder);

  // ---- the FAP editor ----
  // The facial objects that FAPs move, for a button each (indices into scene().face.objects).
  const std::vector<int>& editableObjects() const { return editable_objects_; }
  // The sliders of an object's FAPs, standard order.
  std::vector<FapSlider> slidersOf(int object) const;
  void setFap(fap::Fap fap, int32_t value);
  // Sets the expression to a library entry (viseme or expression name) at `weight`, or blends it
  // in: expression += weight × entry.
  base::Status applyLibrary(const std::string& name, float weight, bool blend);
  void resetExpression();
  const fap::Frame& expression() const { return doc_.expression; }

  // ---- the face editor ----
  // Moves a feature point to its loaded position + offset (metres); the face and its FAPU follow.
  base::Status movePoint(fap::FeaturePointId point, glm::vec3 offset);
  glm::vec3 pointOffset(fap::FeaturePointId point) const;
  // The layout `face fit` proposes points from (the bundled faces'); without it no proposal.
  void setPointTemplate(face::PointTemplate t) { template_ = std::move(t); }
  bool canPropose() const { return template_.has_value(); }
  // Proposes every feature point but the five anchors (3.5, 3.6, 9.3, 8.3, 8.4), which stay where
  // they are now, as `face fit --hint` does: the proposal becomes the face the moves start from
  // (undo does not reach behind it), for the user to adjust.
  base::Status proposePoints();
  const Scene& scene() const { return scene_; }
  // Bumped whenever the face's geometry changes (the window re-uploads it).
  int faceVersion() const { return face_version_; }

  // ---- the animation editor ----
  // Adds a key holding the current expression at fractional time t (replacing one at t).
  void addKey(double t);
  void moveKey(size_t key, double t);
  void deleteKey(size_t key);
  void setDuration(double seconds);
  void setInterpolation(anim::Interpolation interpolation);
  const anim::Animation& animation() const { return doc_.animation; }

  // ---- files: atomic saves; each clears its part's unsaved state ----
  base::Status saveExpression(const std::string& path, const std::string& label);
  base::Status loadExpression(const std::string& path);  // FILE or FILE#LABEL
  base::Status saveAnimation(const std::string& path);
  base::Status loadAnimation(const std::string& path);
  base::Status saveFace(const std::string& path);

  // ---- undo ----
  // Begins an edit: the state now is what undo returns to. Slider drags call it once at the start.
  void checkpoint();
  bool undo();
  bool redo();
  // What has changed since the last save of each part ("expression", "animation", "face").
  std::vector<std::string> unsaved() const;

 private:
  Editor() = default;
  void restore(const EditorSnapshot& s);
  base::Status rebuildFace();

  face::Face original_;
  Scene scene_;
  EditorSnapshot doc_;
  EditorSnapshot saved_expression_, saved_animation_, saved_face_;
  std::vector<EditorSnapshot> undo_, redo_;
  std::vector<int> editable_objects_;
  int face_version_ = 0;
  std::optional<face::PointTemplate> template_;
  bool proposed_ = false;  // the points were proposed since the last save
};

// What the window shows, which a script can set as a user's clicks would.
struct EditorView {
  int tab = 0;        // 0 FAP editor, 1 face editor, 2 animation editor
  int object = -1;    // the FAP editor's selected object (into face.objects)
  int point = -1;     // the face editor's selected feature point (dense index)
  double time = 0.0;  // the animation editor's playhead, fractional 0..1
  bool playing = false;
  std::string render_video;  // a path: the window renders the animation there (then clears it)
};

// Runs an editor script (docs/editor.md): one command per call of step(), so a window can draw
// between them. Errors name the script's file and line.
class EditorScript {
 public:
  static base::Result<EditorScript> read(const std::string& path);
  bool done() const { return next_ >= lines_.size(); }
  // Runs the next command. `screenshot` is called for "screenshot PATH" (the window saves its
  // next frame); quit is reported through `quit`.
  base::Status step(Editor& editor, EditorView& view, bool& quit,
                    const std::function<void(const std::string&)>& screenshot);

 private:
  std::string path_;
  std::vector<std::string> lines_;
  size_t next_ = 0;
};

}  // namespace toon::app
