# Shared build settings and helpers for every toonface target.

# Warnings (errors unless TOON_WERROR is off) and sanitizers go through one interface target that
# every module links, so no target can forget them.
add_library(toon_options INTERFACE)
target_compile_options(toon_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough)
# GCC 12 at -O3 reports -Wrestrict inside std::string's own operator+ (GCC bug 105329): a false
# alarm in the standard library, not in our code.
# It also reports -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's small fixed
# solves inline at -march=native (GCC bug 105593).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(toon_options INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()
if(TOON_WERROR)
  target_compile_options(toon_options INTERFACE -Werror)
endif()
if(TOON_SANITIZE)
  target_compile_options(toon_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(toon_options INTERFACE -fsanitize=address,undefined)
endif()

# toon_require(<what> <debian-package> <found-var>): stop configure with the package to install.
function(toon_require what package found)
  if(NOT ${found})
    message(FATAL_ERROR "toonface needs ${what}: install the Debian package '${package}' "
      "(sudo apt-get install ${package}), or run tools/test, which installs it.")
  endif()
endfunction()

# toon_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...]): one library per folder,
# public headers in <folder>/include/toon/<name>/, exported as toon::<name>.
function(toon_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(toon_${name} STATIC ${ARG_SOURCES})
  add_library(toon::${name} ALIAS toon_${name})
  target_include_directories(toon_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(toon_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE toon_options ${ARG_PRIVATE_DEPS})
endfunction()
