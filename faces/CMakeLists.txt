# faces/ — the face model: facial objects, feature points, glTF load/save, FAPU, the rig (feature-point
# triangles bound per vertex) and per-frame deformation. Bundled faces live in models/.
if(NOT TOON_WASM)  # (the WebAssembly build makes both targets from the headers: cmake/wasm.cmake)
  find_package(glm CONFIG QUIET)
  toon_require("GLM" "libglm-dev" glm_FOUND)
  find_package(TinyGLTF CONFIG QUIET)
  toon_require("tinygltf" "libtinygltf-dev" TinyGLTF_FOUND)
  find_path(TOON_NLOHMANN_JSON nlohmann/json.hpp)
  toon_require("nlohmann-json (tinygltf includes it)" "nlohmann-json3-dev" TOON_NLOHMANN_JSON)
endif()

toon_module(face SOURCES
  src/deform.cpp
  src/face.cpp
  src/face_check.cpp
  src/face_edit.cpp
  src/face_fit.cpp
  src/face_prepare.cpp
  src/feature_triangles.cpp
  src/gltf_read.cpp
  src/gltf_write.cpp
  src/json_depth.cpp
  src/morph_targets.cpp
  src/rig.cpp
  PUBLIC_DEPS toon::fap toon::base glm::glm
  PRIVATE_DEPS TinyGLTF::TinyGLTF)
