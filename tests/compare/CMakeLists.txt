# Tests of the comparison of syncs: the scores against known series, and the compare
# subcommand run as a program on keys made by `phonoscope pose --keys-out`.
phonoscope_test(compare_tests SOURCES compare_test.cpp cli_test.cpp
  LIBS phonoscope_compare nlohmann_json::nlohmann_json)
add_dependencies(compare_tests phonoscope)
