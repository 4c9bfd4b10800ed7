# Batch tests: the manifest reader (CSV, JSON lines, bad rows, inputs kept inside the
# manifest's folder, shards) and one row's outputs in process, and the
# batch command end to end on speech synthesised with espeak-ng at test time: one job
# against two, a killed batch resumed, shards against the unsharded run, bad rows.
phonoscope_test(batch_manifest_tests
  SOURCES manifest_test.cpp clip_test.cpp
  LIBS phonoscope_batch nlohmann_json::nlohmann_json)

phonoscope_test(batch_cli_tests
  SOURCES cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(batch_cli_tests phonoscope)
