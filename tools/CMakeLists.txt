# tools/ — the toonface command line (one file per subcommand) and its benchmarks.
add_executable(toonface
  toonface/main.cpp
  toonface/args.cpp
  toonface/cmd_bench.cpp
  toonface/cmd_fap.cpp
  toonface/bench_fap.cpp
  toonface/bench_chat.cpp
  toonface/bench_deform.cpp
  toonface/bench_dialog.cpp
  toonface/bench_render.cpp
  toonface/bench_speech.cpp
  toonface/bench_video.cpp
  toonface/bench_report.cpp
  toonface/cmd_bot.cpp
  toonface/cmd_chat.cpp
  toonface/cmd_editor.cpp
  toonface/cmd_face.cpp
  toonface/cmd_play.cpp
  toonface/cmd_say.cpp
  toonface/cmd_serve.cpp
  toonface/bench_serve.cpp
  toonface/cmd_shot.cpp
  toonface/cmd_visemes.cpp
  toonface/scene_arg.cpp
  toonface/data_dir.cpp)
find_package(Eigen3 CONFIG QUIET)
toon_require("Eigen (the blendshape baseline of bench deform)" "libeigen3-dev" Eigen3_FOUND)
target_link_libraries(toonface PRIVATE toon::fap toon::face toon::dialog toon::render toon::app toon::web toon::expr Eigen3::Eigen
  toon_options)
# Where serve finds the WebAssembly build's output (below the data folder) and the command that
# makes it.
target_compile_definitions(toonface PRIVATE TOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TOON_WASM_DIR="build-wasm/web" TOON_WASM_BUILD="tools/web-build")

# The generator of the bundled faces (faces/models/*.glb).
add_executable(facegen facegen/facegen.cpp facegen/maker.cpp facegen/builder.cpp facegen/skin.cpp
  facegen/eyes.cpp facegen/brows.cpp facegen/ears.cpp facegen/nose.cpp facegen/mouth.cpp
  facegen/hair.cpp)
target_link_libraries(facegen PRIVATE toon::face toon_options)
# Its topology turns on float comparisons: no fused multiply-adds, so -O1 (asan) and -O3 builds make
# the same faces.
target_compile_options(facegen PRIVATE -ffp-contract=off)
