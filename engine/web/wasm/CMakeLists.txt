# engine/web/wasm — the page's WebAssembly module (preset wasm): fap/, faces/ and the animator's
# sampling as the desktop builds them, behind an embind class (src/bindings.cpp). Output: an ES
# module and its .wasm in build-wasm/web/ (toonface_face.js, toonface_face.wasm), what
# `toonface serve` ships and engine/web/page/src/live_face.js loads. toon::webface, what the
# module holds (a face, its pose, the FAP input and track), builds natively too, for its tests.
toon_module(webface SOURCES src/web_face.cpp
  PUBLIC_DEPS toon::face toon::anim toon::fap toon::base)
if(NOT EMSCRIPTEN)
  return()
endif()
add_executable(toonface_face src/bindings.cpp)
target_link_libraries(toonface_face PRIVATE toon::webface toon_options)
set_target_properties(toonface_face PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/web
  SUFFIX ".js")
# An ES module for browsers (web and worker: the page may deform off its main thread), a factory
# named createToonfaceFace; memory grows only while a face loads.
target_link_options(toonface_face PRIVATE
  --bind
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createToonfaceFace
  -sENVIRONMENT=web,worker
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=16MB
  -sFILESYSTEM=0
  -sDYNAMIC_EXECUTION=0)
# emcc's link runs node scripts that need Debian's node packages (acorn): NODE_PATH names them
# when the node on PATH is not Debian's (NodeSource's). The presets set it too; this keeps a
# plain `cmake --build build-wasm` working.
if(EXISTS /usr/share/nodejs)
  set_target_properties(toonface_face PROPERTIES
    CXX_LINKER_LAUNCHER "${CMAKE_COMMAND};-E;env;NODE_PATH=/usr/share/nodejs")
endif()
