# libFuzzer targets, one per reader. With TOON_FUZZ (preset "fuzz", clang) they are real fuzzers;
# in the ordinary build the same sources link a small main that replays the corpus, as a test.
# targets.txt lists them with their seed folders, one target a line.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS targets.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt TOON_FUZZ_LINES REGEX "^fuzz_")
foreach(line ${TOON_FUZZ_LINES})
  string(REGEX REPLACE "[ \t]+" ";" words "${line}")
  list(POP_FRONT words target)
  set(seeds)
  foreach(folder ${words})
    if(folder STREQUAL "samples")
      list(APPEND seeds ${PROJECT_SOURCE_DIR}/../shared/mpeg4-samples)
    else()
      list(APPEND seeds ${PROJECT_SOURCE_DIR}/${folder})
    endif()
  endforeach()
  set(exe ${target})
  if(TOON_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target} PRIVATE toon::fap toon::face toon::anim toon::dialog toon::audio
      toon::expr toon_options)
  else()
    add_executable(${target}_replay ${target}.cpp replay_main.cpp)
    target_link_libraries(${target}_replay PRIVATE toon::fap toon::face toon::anim toon::dialog
      toon::audio toon::expr toon_options)
    add_test(NAME fuzz.replay.${target} COMMAND ${target}_replay
      ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${seeds})
    set(exe ${target}_replay)
  endif()
  # The targets may compare a module's fast paths with its private reference implementation.
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/fap/src)
  # The serve protocol alone (toon::web links the app, which the fuzz build does not build).
  if(target STREQUAL "fuzz_serve_message")
    target_sources(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/engine/web/src/protocol.cpp)
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/engine/web/include)
  endif()
  # serve's transport: the frame decoder and the head parser alone (pure, over base).
  if(target STREQUAL "fuzz_ws_frame" OR target STREQUAL "fuzz_http_head")
    target_sources(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/engine/web/src/ws_frame.cpp
      ${PROJECT_SOURCE_DIR}/engine/web/src/http_head.cpp)
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/engine/web/src)
  endif()
endforeach()
if(TOON_FUZZ)
  # The fuzz libraries must carry the sanitizers' coverage too.
  target_compile_options(toon_base PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_fap PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_face PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_dialog PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_anim PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_audio PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_expr PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endif()
