# toonface — a C++20 engine for talking cartoon faces driven by MPEG-4 FAPs.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(toonface VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TOON_BUILD_TESTS "Build the doctest suites" ON)
option(TOON_WERROR "Treat warnings as errors" ON)
option(TOON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOON_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

option(TOON_WASM "The WebAssembly build (preset wasm, emscripten): base, fap, faces, the animator's sampling and the page's module" OFF)

include(cmake/toon.cmake)

if(TOON_WASM)
  # The page's module (engine/web/wasm): the same deformation as the desktop's, compiled with
  # emscripten; glm, tinygltf and nlohmann-json are the host's Debian headers (cmake/wasm.cmake).
  include(cmake/wasm.cmake)
  add_subdirectory(base)
  add_subdirectory(fap)
  add_subdirectory(faces)
  add_subdirectory(engine/animation)
  add_subdirectory(engine/web/wasm)
  return()
endif()

add_subdirectory(base)
add_subdirectory(fap)
add_subdirectory(faces)
add_subdirectory(engine/animation)
add_subdirectory(engine/web/wasm)  # (natively: toon::webface alone, for its tests)
add_subdirectory(engine/lipsync)
add_subdirectory(expressions)
add_subdirectory(engine/dialog)
add_subdirectory(engine/speech)
add_subdirectory(engine/audio)
add_subdirectory(engine/talk)
if(NOT TOON_FUZZ)
  add_subdirectory(engine/render)
  add_subdirectory(engine/app)
  add_subdirectory(engine/web)
endif()
if(TOON_FUZZ)
  # The fuzz build (preset "fuzz", clang) holds the libraries and the libFuzzer targets only.
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(tools)
if(TOON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
