# expressions — viseme and emotion FAP sets (sets/), espeak-ng phonemes → visemes, coarticulation
# into the viseme tracks the speech layer plays.
find_path(TOON_NANOFLANN nanoflann.hpp)
toon_require("nanoflann (the retargeting's kd-trees)" "libnanoflann-dev" TOON_NANOFLANN)
find_package(Eigen3 CONFIG QUIET)
toon_require("Eigen (the PDE solves and the alignment)" "libeigen3-dev" Eigen3_FOUND)
toon_module(expr SOURCES
  src/coarticulation.cpp
  src/curve_set.cpp
  src/pde_surface.cpp
  src/retarget.cpp
  src/convert.cpp
  src/phoneme_visemes.cpp
  src/sets.cpp
  PUBLIC_DEPS toon::fap toon::base toon::anim toon::face Eigen3::Eigen)
