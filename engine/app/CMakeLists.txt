# engine/app — wires the pipeline: scenes (face + rig + FAP sets), offline and windowed playback,
# and (with speech) say and the conversation loop.
toon_module(app SOURCES
  src/player.cpp
  src/scene.cpp
  PUBLIC_DEPS toon::anim toon::expr toon::face toon::render)
