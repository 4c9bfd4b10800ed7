# fuzz: libFuzzer targets, one per reader of the program (fuzz/fuzz.h says what each must
# do), built with PHONOSCOPE_FUZZ by Clang; scripts/fuzz.sh builds them, makes their seed
# corpora with the program and runs them. Uses: the readers' libraries.
add_custom_target(fuzz_targets)

# phonoscope_fuzz(NAME LIBS ...): the target fuzz_NAME from NAME.cpp.
function(phonoscope_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}.cpp fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets fuzz_${name})
endfunction()

phonoscope_fuzz(keys_json LIBS phonoscope_keys)
phonoscope_fuzz(keys_csv LIBS phonoscope_keys)
phonoscope_fuzz(fit LIBS phonoscope_speechmap)
phonoscope_fuzz(tracks LIBS phonoscope_speechmap)
phonoscope_fuzz(phones_tsv LIBS phonoscope_speechmap)
phonoscope_fuzz(textgrid LIBS phonoscope_speechmap)
phonoscope_fuzz(rhubarb_json LIBS phonoscope_speechmap)
phonoscope_fuzz(visemes LIBS phonoscope_speechmap)
phonoscope_fuzz(rig LIBS phonoscope_face)
phonoscope_fuzz(landmarks LIBS phonoscope_face)
phonoscope_fuzz(head_mesh LIBS phonoscope_face)
phonoscope_fuzz(character LIBS phonoscope_face)
phonoscope_fuzz(manifest_csv LIBS phonoscope_batch)
phonoscope_fuzz(manifest_jsonl LIBS phonoscope_batch)
phonoscope_fuzz(audio LIBS phonoscope_audio)
