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
  src/png.cpp
  src/antialias.cpp
  src/renderer.cpp
  src/ui_backend.cpp
  src/video.cpp
  src/window.cpp
  PUBLIC_DEPS toon::face
  PRIVATE_DEPS PkgConfig::EPOXY PkgConfig::GLFW PkgConfig::IMGUI ${CMAKE_DL_LIBS})
