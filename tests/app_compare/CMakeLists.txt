# The compare subcommand, run as a program on keys made by `phonoscope pose --keys-out`.
phonoscope_test(compare_cli_tests SOURCES compare_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(compare_cli_tests phonoscope)
