# Export speed: Rhubarb cues and glTF baking per second of dialogue (25 fps tracks).
add_executable(bench_export bench_export.cpp)
target_link_libraries(bench_export PRIVATE phonoscope_exporters phonoscope_face
  nlohmann_json::nlohmann_json benchmark::benchmark benchmark::benchmark_main)
