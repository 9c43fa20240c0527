# engine/animation — keyframed animations (.anim), sampling of animations and .fap streams, clocks.
toon_module(anim SOURCES
  src/animation.cpp
  src/fap_source.cpp
  src/animator.cpp
  src/layers.cpp
  PUBLIC_DEPS toon::fap toon::base)
