# tests/ — doctest suites mirroring the modules, run by ctest (tools/test).
find_package(doctest CONFIG QUIET)
toon_require("doctest" "doctest-dev" doctest_FOUND)
include(doctest)
find_package(Eigen3 CONFIG QUIET)

add_executable(toon_tests
  main.cpp
  base/atomic_file.test.cpp
  base/temporary.test.cpp
  base/bounded_file.test.cpp
  base/float_chars.test.cpp
  base/text_reader.test.cpp
  base/utf8.test.cpp
  fap/expression_lines.test.cpp
  fap/fap_file.test.cpp
  fap/fast_scan.test.cpp
  fap/tables.test.cpp
  fap/fapu.test.cpp
  face/deform.test.cpp
  face/jaw.test.cpp
  face/gltf_io.test.cpp
  face/alloc.test.cpp
  dialog/bot.test.cpp
  dialog/bots.test.cpp
  dialog/learn.test.cpp
  dialog/limits.test.cpp
  dialog/llm_responder.test.cpp
  dialog/conversation.test.cpp
  dialog/first_conversation.test.cpp
  dialog/spoken_text.test.cpp
  dialog/responder.test.cpp
  anim/animation.test.cpp
  anim/layers.test.cpp
  anim/animator.test.cpp
  anim/fap_source.test.cpp
  webface/web_face.test.cpp
  fap/expression_sets.test.cpp
  expr/pde.test.cpp
  expr/retarget.test.cpp
  expr/action_units.test.cpp
  lipsync/coarticulation.test.cpp
  lipsync/mouth_cues.test.cpp
  face/morph_targets.test.cpp
  speech/speech.test.cpp
  audio/wav.test.cpp)
target_link_libraries(toon_tests PRIVATE toon::base toon::fap toon::face toon::anim toon::webface toon::lipsync toon::expr toon::dialog
  toon::speech toon::audio doctest::doctest Eigen3::Eigen
  toon_options)
# The chat-completions tests run cpp-httplib's server on loopback (the client is dialog's).
target_link_libraries(toon_tests PRIVATE PkgConfig::HTTPLIB)
# Reference-vs-fast tests reach the modules' private headers.
target_include_directories(toon_tests PRIVATE ${PROJECT_SOURCE_DIR}/fap/src)
target_compile_definitions(toon_tests PRIVATE
  TOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TOON_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  TOON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
doctest_discover_tests(toon_tests)

# Rendering, offscreen through EGL (Mesa's llvmpipe needs no display and no GPU).
add_executable(toon_render_tests main.cpp render/render.test.cpp render/expressions.test.cpp
  app/editor.test.cpp app/take.test.cpp)
target_link_libraries(toon_render_tests PRIVATE toon::render toon::anim toon::app doctest::doctest
  toon_options)
target_compile_definitions(toon_render_tests PRIVATE TOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TOON_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
# Mesa's driver keeps a few allocations to the end of the process; LeakSanitizer would blame us.
# AddressSanitizer's other checks stay on.
doctest_discover_tests(toon_render_tests PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# The fuzz targets also build here with g++ and replay their corpus and every crash once fixed,
# so they keep compiling and the bugs they found stay fixed.
add_subdirectory(fuzz)

# The command line, run as a user would.
add_test(NAME cli.fap COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/fap.sh $<TARGET_FILE:toonface>
  ${PROJECT_SOURCE_DIR}/../shared/mpeg4-samples)
add_test(NAME cli.face COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/face.sh $<TARGET_FILE:toonface>
  $<TARGET_FILE:facegen> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.play COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/play.sh $<TARGET_FILE:toonface>
  ${PROJECT_SOURCE_DIR}/../shared/mpeg4-samples)
# A real GLFW window on a virtual X display.
add_test(NAME cli.window COMMAND xvfb-run -a -s "-screen 0 800x600x24"
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/window.sh $<TARGET_FILE:toonface>)
add_test(NAME cli.say COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/say.sh $<TARGET_FILE:toonface>)
add_test(NAME cli.visemes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/visemes.sh
  $<TARGET_FILE:toonface> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.pictures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/pictures.sh
  $<TARGET_FILE:toonface> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.editor COMMAND xvfb-run -a -s "-screen 0 1200x760x24"
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/editor.sh $<TARGET_FILE:toonface>)
add_test(NAME cli.chat COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/chat.sh $<TARGET_FILE:toonface>
  ${PROJECT_SOURCE_DIR})
# Mesa's driver keeps a few allocations to the end of the process (see the render tests above).
set_tests_properties(cli.face cli.play cli.window cli.say cli.chat cli.visemes cli.pictures cli.editor
  PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
# Sound through RtAudio into a PulseAudio null sink the script starts.
# Then the server killed mid-play, under the device test and under `say` in a window.
add_test(NAME audio.device COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/audio.sh
  $<TARGET_FILE:toon_tests> $<TARGET_FILE:toonface>)
set_tests_properties(audio.device PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
# Signals during every kind of save: a preloaded fsync that waits holds each save while its
# temporary is there (test-only, no sanitizers: it is loaded into the toonface under test).
add_library(toon_hold_fsync MODULE cli/hold_fsync.cpp)
target_link_libraries(toon_hold_fsync PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME cli.signals COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/signals.sh $<TARGET_FILE:toonface>
  $<TARGET_FILE:toon_hold_fsync> ${PROJECT_SOURCE_DIR}/../shared/mpeg4-samples)
set_tests_properties(cli.signals PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:verify_asan_link_order=0")
# Faults met for real: ffmpeg killed mid-encode.
add_test(NAME cli.faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults.sh $<TARGET_FILE:toonface>)
set_tests_properties(cli.faults PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
# Every command's --help names what it takes; the conventions of the command line.
add_test(NAME cli.help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/help.sh $<TARGET_FILE:toonface>
  ${PROJECT_SOURCE_DIR})
add_test(NAME cli.conventions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/conventions.sh
  $<TARGET_FILE:toonface> ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(cli.help cli.conventions PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
# Every line of the README's tour.
add_test(NAME cli.readme COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme.sh $<TARGET_FILE:toonface>
  ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.readme PROPERTIES TIMEOUT 1200 ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
add_test(NAME cli.bot COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bot.sh $<TARGET_FILE:toonface>
  ${PROJECT_SOURCE_DIR})
# --responder against a chat-completions server the test starts on loopback.
add_test(NAME cli.responder COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/responder.sh
  $<TARGET_FILE:toonface>)
# A dlopen'd library the headless chat loads and unloads leaves 112 bytes LSan can only name
# "unknown module" (so lsan.supp cannot); the responder's own code runs with leak checks in the
# llm_responder doctests.
set_tests_properties(cli.responder PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# tools/run and tools/test on a machine missing packages (fake dpkg-query, apt-get, sudo, cmake).
add_test(NAME tools.install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/install.sh ${PROJECT_SOURCE_DIR})

# The sources as .clang-format lays them out.
add_test(NAME format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format.sh ${PROJECT_SOURCE_DIR})

# The web: takes and faces as glTF (Khronos glTF-Validator, three.js under node) and the .html
# take in headless Chromium. They need engine/web/page's npm packages (tools/test runs npm ci).
add_test(NAME web.gltf COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/gltf.sh $<TARGET_FILE:toonface>
  ${PROJECT_SOURCE_DIR})
add_test(NAME web.browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/browser.sh
  $<TARGET_FILE:toonface> ${PROJECT_SOURCE_DIR})
set_tests_properties(web.gltf web.browser PROPERTIES TIMEOUT 600 ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# The page's WebAssembly module (build-wasm, made by tools/web-build) against the native
# deformation of the same face and line, in headless Chromium; toon_deform_dump prints the
# native one.
add_executable(toon_deform_dump web/deform_dump.cpp)
target_link_libraries(toon_deform_dump PRIVATE toon::face toon::fap toon::base toon_options)
add_test(NAME web.wasm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/wasm.sh
  $<TARGET_FILE:toon_deform_dump> $<TARGET_FILE:toonface> ${PROJECT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/build-wasm/web)
# (toonface shot draws with Mesa, which keeps a few allocations to the end: no leak checks)
set_tests_properties(web.wasm PROPERTIES TIMEOUT 600 ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# toonface serve: the protocol, its bounds and its HTTP as users and attackers meet them
# (serve.py, its own small WebSocket client); the chat page in headless Chromium; a small load
# test (bench serve: 4 clients × 3 turns, every reply checked whole).
add_test(NAME web.serve COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/web/serve.py
  $<TARGET_FILE:toonface>)
add_test(NAME web.serve_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/serve_browser.sh
  $<TARGET_FILE:toonface> ${PROJECT_SOURCE_DIR})
add_test(NAME web.serve_load COMMAND $<TARGET_FILE:toonface> bench serve --clients 4 --turns 3)
# serve --responder: a fake chat-completions endpoint's streamed reply and mood reach the page.
add_test(NAME web.serve_responder COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/web/serve_responder.py
  $<TARGET_FILE:toonface>)
set_tests_properties(web.serve web.serve_browser web.serve_load web.serve_responder PROPERTIES
  TIMEOUT 600)

# toon::web: the protocol's encoding and its rejections, a turn streamed against the same turn
# whole.
# serve's own transport: the WebSocket frame decoder, the HTTP head parser and the server on
# loopback (their headers are toon_web's private ones).
add_executable(toon_web_tests main.cpp web/protocol.test.cpp web/turn.test.cpp
  web/ws_frame.test.cpp web/http_head.test.cpp web/transport.test.cpp)
target_link_libraries(toon_web_tests PRIVATE toon::web doctest::doctest toon_options)
target_include_directories(toon_web_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/web/src)
# The hostile-client suite (issue 33) against toonface serve itself: each attack while a normal
# client chats, whose p95 line → first FAP, GET / and new session must stay under 1 s (run alone:
# it measures). tests/web/hostile.py --transport runs it against the transport with a stand-in
# turn (toon_transport_server), by hand.
add_executable(toon_transport_server web/transport_server.cpp)
target_link_libraries(toon_transport_server PRIVATE toon::web toon_options)
target_include_directories(toon_transport_server PRIVATE ${PROJECT_SOURCE_DIR}/engine/web/src)
add_test(NAME web.hostile COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/web/hostile.py
  --serve $<TARGET_FILE:toonface>)
# (Under the asan preset, freed memory would wait in ASan's quarantine and the churn's RSS grow:
# none is kept. The release build ignores the variable.)
set_tests_properties(web.hostile PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:quarantine_size_mb=0")
target_compile_definitions(toon_web_tests PRIVATE TOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(toon_web_tests)

# toon::talk: the one turn (chat, say and serve run it), with espeak-ng speaking.
add_executable(toon_talk_tests main.cpp talk/turn.test.cpp talk/input.test.cpp)
target_link_libraries(toon_talk_tests PRIVATE toon::talk doctest::doctest toon_options)
target_compile_definitions(toon_talk_tests PRIVATE TOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(toon_talk_tests)
