# engine/render — the only code that includes GL, GLFW and EGL: an offscreen GL 3.3 context (EGL;
# Mesa works without a display or GPU), a GLFW window, the cel-shaded renderer, PNG and video out.
find_package(PkgConfig QUIET)
toon_require("pkg-config" "pkg-config" PkgConfig_FOUND)
pkg_check_modules(EPOXY QUIET IMPORTED_TARGET epoxy)
toon_require("libepoxy (GL and EGL loading)" "libepoxy-dev" EPOXY_FOUND)
pkg_check_modules(GLFW QUIET IMPORTED_TARGET glfw3)
toon_require("GLFW (windows)" "libglfw3-dev" GLFW_FOUND)
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
toon_require("Dear ImGui (its GLFW and OpenGL 3 backends)" "libimgui-dev" IMGUI_FOUND)
find_path(TOON_STB_WRITE stb/stb_image_write.h)
toon_require("stb_image_write" "libstb-dev" TOON_STB_WRITE)
toon_module(render SOURCES
  src/offscreen.cpp
  src/decode_image.cpp
  src/image.cpp
  src/write_image.cpp
  src/antialias.cpp
  src/renderer.cpp
  src/ui_backend.cpp
  src/video.cpp
  src/window.cpp
  PUBLIC_DEPS toon::face
  PRIVATE_DEPS PkgConfig::EPOXY PkgConfig::GLFW PkgConfig::IMGUI ${CMAKE_DL_LIBS})

# The renderer's GLSL lives in src/shaders/NAME.glsl; each becomes a C++ string, kNameGlsl in
# shaders/NAME.glsl.h of the build folder (cel.vert.glsl: kCelVertGlsl), made again when the file
# changes (file(CONFIGURE) rewrites a header only when its text changes).
set(TOON_SHADERS cel.vert cel.frag)
foreach(shader ${TOON_SHADERS})
  set(glsl ${CMAKE_CURRENT_SOURCE_DIR}/src/shaders/${shader}.glsl)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${glsl})
  file(READ ${glsl} TOON_GLSL_TEXT)
  if(TOON_GLSL_TEXT MATCHES "\\)glsl\"")
    message(FATAL_ERROR "${glsl} holds )glsl\", which ends the C++ string it is embedded in")
  endif()
  string(REPLACE "." ";" words ${shader})
  set(TOON_GLSL_NAME "k")
  foreach(word ${words} glsl)
    string(SUBSTRING ${word} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${word} 1 -1 rest)
    string(APPEND TOON_GLSL_NAME ${first}${rest})
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shaders/${shader}.glsl.h
    CONTENT "// Made from src/shaders/${shader}.glsl by engine/render/CMakeLists.txt; edit that file.\n#pragma once\ninline constexpr const char* @TOON_GLSL_NAME@ = R\"glsl(\n@TOON_GLSL_TEXT@)glsl\";\n"
    @ONLY)
endforeach()
target_include_directories(toon_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
