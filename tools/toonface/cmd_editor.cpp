// toonface editor: Tinky's design environment — FAP, face and animation editors beside the face.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>

#include "command.h"
#include "data_dir.h"
#include "scene_arg.h"
#include "toon/app/editor_window.h"
#include "toon/app/player.h"

namespace toon::cli {
namespace {

constexpr std::string_view kHelp =
    "usage:\n"
    "  toonface editor [--face F] [--sets DIR] [--script FILE]\n"
    "      a window (needs a display; xvfb-run works) with the face (pip) and three editors:\n"
    "      FAP editor: a button per facial object, sliders for its FAPs, the viseme and\n"
    "        expression libraries applied or blended, expressions saved and loaded as 68-value\n"
    "        lines; face editor: click a feature point, move it, FAPU update, propose the\n"
    "        other points from the five anchors (as face fit does from hints), save a new glTF;\n"
    "      animation editor: keys at fractional times, play, scrub, interpolation, .anim files,\n"
    "        render to video. Undo/redo (Ctrl+Z/Ctrl+Y); quitting with unsaved work asks first.\n"
    "      --script FILE runs editor commands, one a frame (docs/editor.md), and exits.\n";

int run(Args& args) {
  if (args.wantsHelp()) {
    std::fwrite(kHelp.data(), 1, kHelp.size(), stdout);
    return 0;
  }
  const SceneArgs scene_args = takeSceneArgs(args);
  const std::string script = args.option("--script").value_or("");
  if (!args.finish()) return 2;
  if (scene_args.size || scene_args.background) {
    return usageError(args,
                      "the window sets the size and colours; --size and --background are "
                      "for pictures and videos");
  }
  if (!app::windowAvailable()) {
    std::fprintf(stderr,
                 "%s: needs a display, and there is none (DISPLAY is not set); on a virtual one: "
                 "xvfb-run -a tools/run editor\n",
                 args.program().c_str());
    return 1;
  }
  auto editor = app::Editor::open(scene_args.face, scene_args.sets);
  if (!editor) {
    std::fprintf(stderr, "%s\n(the bundled faces, by name or path: toonface face list)\n",
                 editor.error().text().c_str());
    return 1;
  }
  // The face tab proposes points from the bundled faces' layout where it can be read.
  if (auto t = bundledPointTemplate(); t) editor.value().setPointTemplate(std::move(t.value()));
  if (base::Status s = app::editInWindow(editor.value(), script); !s) {
    std::fprintf(stderr, "%s: %s\n", args.program().c_str(), s.error().text().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

const Command& editorCommand() {
  static const Command c{"editor", "edit FAPs, faces and animations in a window", kHelp, run};
  return c;
}

}  // namespace toon::cli
