# tools/ — the toonface command line (one file per subcommand) and its benchmarks.
add_executable(toonface
  toonface/main.cpp
  toonface/args.cpp
  toonface/cmd_bench.cpp
  toonface/cmd_fap.cpp
  toonface/bench_fap.cpp
  toonface/load_stream.cpp)
target_link_libraries(toonface PRIVATE toon::fap toon_options)

# The generator of the bundled faces (faces/models/*.glb).
add_executable(facegen facegen/facegen.cpp facegen/preview.cpp)
target_link_libraries(facegen PRIVATE toon::face toon_options)
