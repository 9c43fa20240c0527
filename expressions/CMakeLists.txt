# expressions — viseme and emotion FAP sets (sets/), espeak-ng phonemes → visemes, coarticulation
# into the viseme tracks the speech layer plays.
toon_module(expr SOURCES
  src/coarticulation.cpp
  src/phoneme_visemes.cpp
  src/sets.cpp
  PUBLIC_DEPS toon::fap toon::anim)
