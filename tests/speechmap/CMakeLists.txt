# Speech map tests: timelines, phoneme files and mouth cues, visemes, phonetic keys, alignment, sync CLI.
phonoscope_test(test_speechmap
  SOURCES test_timeline.cpp test_phonemes.cpp test_cue_files.cpp test_visemes.cpp test_phonetic.cpp
    test_tracks.cpp test_fitted.cpp test_seal.cpp test_learn.cpp
  LIBS phonoscope_speechmap phonoscope_audio phonoscope_face)

# The sync subcommand, run as a program (needs the phonoscope binary built).
phonoscope_test(test_sync_cli
  SOURCES test_sync_cli.cpp
  LIBS phonoscope_speechmap phonoscope_recognition)
add_dependencies(test_sync_cli phonoscope)

# Phonetic sync against the traced mouth on the GRID clips (needs the tracer).
phonoscope_test(test_sync_reference
  SOURCES test_sync_reference.cpp
  LIBS phonoscope_speechmap phonoscope_recognition phonoscope_audio phonoscope_fitting phonoscope_trace phonoscope_compare)
