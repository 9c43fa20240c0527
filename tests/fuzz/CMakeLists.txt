# libFuzzer targets, one per reader. With TOON_FUZZ (preset "fuzz", clang) they are real fuzzers;
# in the ordinary build the same sources link a small main that replays the corpus, as a test.
set(TOON_FUZZ_TARGETS fuzz_fap_file fuzz_expression_lines fuzz_gltf fuzz_aiml fuzz_anim fuzz_wav fuzz_curves)
set(TOON_SAMPLES ${PROJECT_SOURCE_DIR}/../shared/mpeg4-samples)

foreach(target ${TOON_FUZZ_TARGETS})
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
    set(seeds ${TOON_SAMPLES})
    if(target STREQUAL "fuzz_gltf")
      set(seeds ${PROJECT_SOURCE_DIR}/faces/models)
    elseif(target STREQUAL "fuzz_wav")
      set(seeds)
    elseif(target STREQUAL "fuzz_curves")
      set(seeds ${PROJECT_SOURCE_DIR}/expressions/templates/generic)
    elseif(target STREQUAL "fuzz_aiml")
      set(seeds ${PROJECT_SOURCE_DIR}/engine/dialog/bots/toon/aiml)
    endif()
    add_test(NAME fuzz.replay.${target} COMMAND ${target}_replay
      ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${seeds})
    set(exe ${target}_replay)
  endif()
  # The targets may compare a module's fast paths with its private reference implementation.
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/fap/src)
endforeach()
if(TOON_FUZZ)
  # The fuzz libraries must carry the sanitizers' coverage too.
  target_compile_options(toon_fap PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_face PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_dialog PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_anim PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_audio PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_compile_options(toon_expr PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endif()
