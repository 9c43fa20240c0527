# engine/app — wires the pipeline: scenes (face + rig + FAP sets), offline and windowed playback,
# speech for the face, and the conversation loop.
find_package(PkgConfig QUIET)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
toon_require("Dear ImGui (the chat's overlay and the editor's panels)" "libimgui-dev" IMGUI_FOUND)
toon_module(app SOURCES
  src/camera.cpp
  src/chat.cpp
  src/chat_overlay.cpp
  src/chat_window.cpp
  src/editor.cpp
  src/editor_window.cpp
  src/player.cpp
  src/say_window.cpp
  src/scene.cpp
  src/take.cpp
  src/take_cues.cpp
  src/take_gltf.cpp
  src/take_html.cpp
  PUBLIC_DEPS toon::talk toon::anim toon::lipsync toon::face toon::render toon::speech toon::audio
  toon::dialog
  PRIVATE_DEPS PkgConfig::IMGUI)

# The web player for .html takes, bundled from engine/web/page at build time (cmake/embed_player.cmake).
set(TOON_PLAYER_JS ${CMAKE_CURRENT_BINARY_DIR}/player_js.cpp)
add_custom_target(toon_player_js
  COMMAND ${CMAKE_COMMAND} -DPAGE=${PROJECT_SOURCE_DIR}/engine/web/page -DOUT=${TOON_PLAYER_JS}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_player.cmake
  BYPRODUCTS ${TOON_PLAYER_JS}
  COMMENT "Bundling the web player (three.js) where engine/web/page/node_modules is")
target_sources(toon_app PRIVATE ${TOON_PLAYER_JS})
target_include_directories(toon_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
add_dependencies(toon_app toon_player_js)
set_source_files_properties(${TOON_PLAYER_JS} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
