# compare (SPEC 7): syncs scored against the actor's traced mouth (errors, r, lag,
# closures, over-articulation), the report, the plot of the openings, the side-by-side
# video. Uses: speechmap, keys, fitting (model space), face, render, image, audio, common.
phonoscope_library(compare)
target_link_libraries(phonoscope_compare PUBLIC phonoscope_speechmap phonoscope_keys phonoscope_render
  nlohmann_json::nlohmann_json PRIVATE phonoscope_fitting phonoscope_audio phonoscope_image)
