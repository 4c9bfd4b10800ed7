# Tests of the phonoscope command as a whole: the bad-input matrix (every subcommand over
# missing, unreadable and folder inputs, outputs that cannot or must not be written, and
# extreme option values), run on inputs the program makes itself.
phonoscope_test(cli_bad_input_tests
  SOURCES bad_input_test.cpp program.cpp
  LIBS)
add_dependencies(cli_bad_input_tests phonoscope)
