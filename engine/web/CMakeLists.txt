# engine/web — `toonface serve`: its own HTTP + WebSocket transport (POSIX sockets, epoll: bounded
# in every size, count and time a stranger controls), sessions, the streaming protocol; the chat
# page it serves is embedded from engine/web/page at build time.
toon_module(web SOURCES
  src/protocol.cpp
  src/server.cpp
  src/turn.cpp
  src/client.cpp
  src/ws_frame.cpp
  src/http_head.cpp
  src/transport.cpp
  PUBLIC_DEPS toon::talk toon::face toon::dialog toon::speech toon::lipsync toon::anim)

set(TOON_PAGE_FILES ${CMAKE_CURRENT_BINARY_DIR}/page_files.cpp)
add_custom_target(toon_page_files
  COMMAND ${CMAKE_COMMAND} -DPAGE=${PROJECT_SOURCE_DIR}/engine/web/page -DOUT=${TOON_PAGE_FILES}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_page.cmake
  BYPRODUCTS ${TOON_PAGE_FILES}
  COMMENT "Bundling the chat page (three.js) where engine/web/page/node_modules is")
target_sources(toon_web PRIVATE ${TOON_PAGE_FILES})
add_dependencies(toon_web toon_page_files)
set_source_files_properties(${TOON_PAGE_FILES} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
