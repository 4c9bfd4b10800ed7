# recognition: phone timings from the sound: a transcript force-aligned with PocketSphinx
# (Debian's US English model). Public header: recognition/align.h. Uses: speechmap (the
# phone timing type), PocketSphinx.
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
target_include_directories(phonoscope_recognition PRIVATE ${_sphinx_includes})
target_link_libraries(phonoscope_recognition PUBLIC phonoscope_speechmap PRIVATE ${POCKETSPHINX_LINK_LIBRARIES})
