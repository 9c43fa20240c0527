# cmake -DPAGE=<engine/web/page> -DOUT=<player_js.cpp> -P embed_player.cmake
# Bundles the web player (engine/web/page/src/player.js with three.js from node_modules) with
# esbuild and writes it into a C++ source as string pieces, for the .html take writer. Where
# node_modules is missing (npm ci not run: tools/run's chat never needs it) the source says so
# and `--out x.html` fails with one line saying how to get it. Runs at every build; the source is
# rewritten only when it changes.
include("${CMAKE_CURRENT_LIST_DIR}/embed_pieces.cmake")
set(esbuild "${PAGE}/node_modules/.bin/esbuild")
set(built false)
set(pieces "")
if(EXISTS "${esbuild}" AND EXISTS "${PAGE}/node_modules/three/package.json")
  execute_process(COMMAND "${esbuild}" "${PAGE}/src/player.js" --bundle --format=iife --minify
                          --log-level=warning "--outfile=${OUT}.js"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "esbuild could not bundle the web player: ${err}")
  endif()
  file(READ "${OUT}.js" js)
  toon_pieces("${js}" pieces "the bundled player")
  set(built true)
endif()
file(WRITE "${OUT}.tmp"
  "// Written by cmake/embed_player.cmake from engine/web/page (esbuild + three.js): do not edit.\n"
  "#include \"player_js.h\"\n\nnamespace toon::app {\n\nconst bool kPlayerBuilt = ${built};\n\n"
  "std::string playerScript() {\n  static const char* const kPieces[] = {\n${pieces}    \"\"};\n"
  "  std::string out;\n  for (const char* p : kPieces)\n    out += p;\n  return out;\n}\n\n"
  "}  // namespace toon::app\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${OUT}.tmp" "${OUT}")
