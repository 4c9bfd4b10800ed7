# The command line's shared habits, run as a program: '-' for standard input and output,
# -o DIR/, export's format from the extension, subcommand suggestions and aliases,
# --progress json, and messages that never name a temporary file.
phonoscope_test(cli_tests
  SOURCES habits_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_tests phonoscope)
