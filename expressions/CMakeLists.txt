# expressions — viseme and emotion FAP sets (sets/), phoneme → viseme tables, coarticulation.
toon_module(expr SOURCES
  src/sets.cpp
  PUBLIC_DEPS toon::fap)
