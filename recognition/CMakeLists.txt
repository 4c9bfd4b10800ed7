# recognition: phone timings from the sound: a transcript force-aligned with PocketSphinx
# (Debian's US English model). Public header: recognition/align.h; internal:
# recognition/detail/; the module: recognition/module/. Uses: speechmap (the phone timing
# type), PocketSphinx (in the module).
find_package(PkgConfig REQUIRED)
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx)
# Debian's pocketsphinx.pc names /usr/include/sphinxbase, which does not exist: keep the
# include folders that do.
set(_sphinx_includes "")
foreach(_dir ${POCKETSPHINX_INCLUDE_DIRS})
  if(EXISTS "${_dir}")
    list(APPEND _sphinx_includes "${_dir}")
  endif()
endforeach()
phonoscope_library(recognition)
target_link_libraries(phonoscope_recognition PUBLIC phonoscope_speechmap PRIVATE phonoscope_audio phonoscope_common)
# PocketSphinx, loaded by the commands that align (recognition/detail/aligner_module.h).
phonoscope_module(recognition LIBS phonoscope_recognition ${POCKETSPHINX_LINK_LIBRARIES})
target_include_directories(phonoscope_recognition_module_objects PRIVATE ${_sphinx_includes})
