# pipeline (SPEC 1): the stages as functions on typed data (traceKeys, syncFromTranscript,
# syncFromKeys, renderTracks, runPipeline...) and the demo. Public headers:
# pipeline/pipeline.h, pipeline/demo.h. Uses: every stage library.
phonoscope_library(pipeline)
target_link_libraries(phonoscope_pipeline PUBLIC phonoscope_audio phonoscope_keys phonoscope_trace
  phonoscope_fitting phonoscope_recognition phonoscope_speechmap phonoscope_render phonoscope_compare
  nlohmann_json::nlohmann_json)
