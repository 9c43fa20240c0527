# cmake -DPAGE=<engine/web/page> -DOUT=<page_files.cpp> -P embed_page.cmake
# Bundles the chat page's script (engine/web/page/src/serve.js, with three.js and live_face.js)
# with esbuild and writes it, with the page's index.html and app.css, into a C++ source as string
# pieces, for `toonface serve`. Where node_modules is missing (npm ci not run: tools/run's chat
# never needs it) the script is empty and serve says how to get it. Runs at every build; the
# source is rewritten only when it changes.
set(esbuild "${PAGE}/node_modules/.bin/esbuild")
set(built false)
include("${CMAKE_CURRENT_LIST_DIR}/embed_pieces.cmake")
set(js "")
if(EXISTS "${esbuild}" AND EXISTS "${PAGE}/node_modules/three/package.json")
  execute_process(COMMAND "${esbuild}" "${PAGE}/src/serve.js" --bundle --format=esm --minify
                          --log-level=warning "--outfile=${OUT}.js"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "esbuild could not bundle the chat page: ${err}")
  endif()
  file(READ "${OUT}.js" js)
  set(built true)
endif()
file(READ "${PAGE}/serve/index.html" html)
file(READ "${PAGE}/serve/app.css" css)
toon_pieces("${js}" js_pieces "the page's script")
toon_pieces("${html}" html_pieces "the page's index.html")
toon_pieces("${css}" css_pieces "the page's app.css")
file(WRITE "${OUT}.tmp"
  "// Written by cmake/embed_page.cmake from engine/web/page (esbuild + three.js): do not edit.\n"
  "#include \"page_files.h\"\n\nnamespace toon::web {\nnamespace {\n\n"
  "std::string joined(const char* const* pieces) {\n  std::string out;\n"
  "  for (; **pieces != '\\0'; ++pieces)\n    out += *pieces;\n  return out;\n}\n\n}  // namespace\n\n"
  "bool pageBuilt() {\n  return ${built};\n}\n\n"
  "std::string pageScript() {\n  static const char* const kPieces[] = {\n${js_pieces}    \"\"};\n"
  "  return joined(kPieces);\n}\n\n"
  "std::string pageHtml() {\n  static const char* const kPieces[] = {\n${html_pieces}    \"\"};\n"
  "  return joined(kPieces);\n}\n\n"
  "std::string pageStyle() {\n  static const char* const kPieces[] = {\n${css_pieces}    \"\"};\n"
  "  return joined(kPieces);\n}\n\n"
  "}  // namespace toon::web\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${OUT}.tmp" "${OUT}")
