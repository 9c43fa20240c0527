# engine/dialog — the Responders: the AIML 1.0.1/2.0 interpreter with the bundled bot (bots/), and
# a chat-completions client (the only module that includes cpp-httplib). Depends on pugixml.
find_package(pugixml CONFIG QUIET)
toon_require("pugixml" "libpugixml-dev" pugixml_FOUND)
find_package(PkgConfig QUIET)
toon_require("pkg-config" "pkg-config" PkgConfig_FOUND)
# Debian builds it as a library with OpenSSL, zlib and brotli: its flags must match the header's.
pkg_check_modules(HTTPLIB QUIET IMPORTED_TARGET GLOBAL cpp-httplib)
toon_require("cpp-httplib" "libcpp-httplib-dev" HTTPLIB_FOUND)
toon_module(dialog SOURCES
  src/aiml_responder.cpp
  src/bot.cpp
  src/chat_stream.cpp
  src/check.cpp
  src/conversation_set.cpp
  src/date_time.cpp
  src/evaluate.cpp
  src/graph.cpp
  src/llm_responder.cpp
  src/side_files.cpp
  src/substitution.cpp
  src/template_tree.cpp
  src/text.cpp
  PUBLIC_DEPS toon::base
  PRIVATE_DEPS pugixml::pugixml PkgConfig::HTTPLIB)
