# The WebAssembly build's third-party code (preset wasm): glm, tinygltf and nlohmann-json from the
# host's Debian packages, header-only for emscripten. Their folders are linked into one include
# folder of the build (the host's /usr/include itself would bring glibc's headers over
# emscripten's libc); tinygltf, a compiled library on Debian, is compiled here from its header.
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "TOON_WASM builds with emscripten's toolchain: cmake --preset wasm")
endif()
set(TOON_HOST_INCLUDE ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${TOON_HOST_INCLUDE})
foreach(header glm nlohmann tiny_gltf.h)
  if(NOT EXISTS /usr/include/${header})
    message(FATAL_ERROR "the WebAssembly build needs /usr/include/${header}: install libglm-dev, "
      "libtinygltf-dev and nlohmann-json3-dev (tools/packages.txt names them)")
  endif()
  file(CREATE_LINK /usr/include/${header} ${TOON_HOST_INCLUDE}/${header} SYMBOLIC)
endforeach()

add_library(toon_wasm_glm INTERFACE)
target_include_directories(toon_wasm_glm SYSTEM INTERFACE ${TOON_HOST_INCLUDE})
add_library(glm::glm ALIAS toon_wasm_glm)

# tinygltf without its image and file code: toonface keeps images as their bytes and reads a
# face's files through its own callbacks; no exceptions (emscripten's default build has none).
add_library(toon_wasm_tinygltf STATIC ${PROJECT_SOURCE_DIR}/engine/web/wasm/src/tinygltf.cpp)
target_include_directories(toon_wasm_tinygltf SYSTEM PUBLIC ${TOON_HOST_INCLUDE})
target_compile_definitions(toon_wasm_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE
  TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE TINYGLTF_NO_FS TINYGLTF_NOEXCEPTION
  JSON_NOEXCEPTION)
add_library(TinyGLTF::TinyGLTF ALIAS toon_wasm_tinygltf)
