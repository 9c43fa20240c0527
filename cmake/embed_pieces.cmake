# toon_pieces(TEXT VAR WHAT): TEXT as C++ raw-string pieces of at most 30000 characters (what
# compilers take in one literal), one `R"toonjs(...)toonjs",` a line, into VAR; a TEXT holding the
# delimiter stops the build, naming WHAT. Included by embed_player.cmake and embed_page.cmake.
function(toon_pieces text var what)
  string(FIND "${text}" ")toonjs\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${what} holds the raw string's delimiter )toonjs\"")
  endif()
  set(out "")
  string(LENGTH "${text}" length)
  set(at 0)
  while(at LESS length)
    string(SUBSTRING "${text}" ${at} 30000 piece)
    string(APPEND out "    R\"toonjs(${piece})toonjs\",\n")
    math(EXPR at "${at} + 30000")
  endwhile()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()
