# batch: clips by the hundred from a manifest (CSV, JSON lines): rows checked, their
# outputs' state, one clip made by the pipeline, worker processes, shards. Public header:
# batch/batch.h. Uses: pipeline, recognition, render, common, nlohmann-json.
phonoscope_library(batch)
target_link_libraries(phonoscope_batch PUBLIC phonoscope_pipeline phonoscope_common nlohmann_json::nlohmann_json)
