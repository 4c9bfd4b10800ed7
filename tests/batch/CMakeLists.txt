# Batch tests: the manifest reader (CSV, JSON lines, bad rows, inputs kept inside the
# manifest's folder, shards) and one row's outputs in process, and the
# batch command end to end on speech synthesised with espeak-ng at test time: one job
# against two, a killed batch resumed, shards against the unsharded run, bad rows. And the
# README's Slurm job array on a real Slurm (slurm_test.sh; skipped when Slurm is not
# installed or not running).
phonoscope_test(batch_manifest_tests
  SOURCES manifest_test.cpp clip_test.cpp labels_test.cpp
  LIBS phonoscope_batch nlohmann_json::nlohmann_json)

phonoscope_test(batch_cli_tests
  SOURCES cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(batch_cli_tests phonoscope)

add_test(NAME batch_slurm
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh" "$<TARGET_FILE:phonoscope>")
set_tests_properties(batch_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
