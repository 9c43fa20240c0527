# base/ — what every module shares and nothing else: the Result/Error type, atomic saves, bounded,
# confined file reading (regular files only, size caps, names resolved inside the naming file's
# folder), the line and token reader of the text formats, UTF-8, and notices said once.
# Depends on nothing.
toon_module(base SOURCES
  src/atomic_file.cpp
  src/temporary.cpp
  src/bounded_file.cpp
  src/float_chars.cpp
  src/json_string.cpp
  src/line_input.cpp
  src/notices.cpp
  src/result.cpp
  src/text_reader.cpp
  src/utf8.cpp)
