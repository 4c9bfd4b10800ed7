# The command line's shared habits, run as a program: '-' for standard input and output,
# -o DIR/, export's format from the extension, subcommand suggestions and aliases,
# --progress json, and messages that never name a temporary file.
phonoscope_test(cli_tests
  SOURCES habits_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_tests phonoscope)
# Tests of the phonoscope command as a whole: the bad-input matrix (every subcommand over
# missing, unreadable and folder inputs, outputs that cannot or must not be written, and
# extreme option values), run on inputs the program makes itself.
phonoscope_test(cli_bad_input_tests
  SOURCES bad_input_test.cpp program.cpp
  LIBS)
add_dependencies(cli_bad_input_tests phonoscope)
