# The pipeline as users run it: trace, sync, compare on the GRID clips; run and demo end
# to end (clips checked with ffprobe).
phonoscope_test(pipeline_tests SOURCES pipeline_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(pipeline_tests phonoscope)
