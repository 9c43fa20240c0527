# base/ — what every module shares and nothing else: the Result/Error type and bounded, confined
# file reading (regular files only, size caps, names resolved inside the naming file's folder).
# Depends on nothing.
toon_module(base SOURCES
  src/bounded_file.cpp
  src/result.cpp)
