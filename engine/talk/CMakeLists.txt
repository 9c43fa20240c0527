# engine/talk — the turn: a responder's reply → sentences → a voice → phonemes → visemes → the
# speech track, streamed to a listener (the chat window, headless chat, say, serve); the one
# place for the caps and defaults of a turn.
toon_module(talk SOURCES
  src/input.cpp
  src/responders.cpp
  src/spoken.cpp
  src/staging.cpp
  src/turn.cpp
  src/voice.cpp
  PUBLIC_DEPS toon::dialog toon::speech toon::lipsync toon::anim toon::fap toon::base)
