# The commands the docs show, run on the built tree. Not in sanitized builds: the commands are the same
# binaries the suite already runs there, and a walk trained or fitted under the sanitizers takes minutes.
if(NOT FUZZYGAIT_SANITIZE)
  fuzzygait_add_test(test_docs SOURCES documented_commands.cpp documented_commands_test.cpp)
  add_dependencies(test_docs fuzzygait)
endif()

# The README's first walks run: the C one up ten stairs (its hip past 3 m by six seconds), the C++ one too.
add_test(NAME docs.first_walk_c COMMAND first_walk)
set_tests_properties(docs.first_walk_c PROPERTIES PASS_REGULAR_EXPRESSION " 6.00 s  hip at x [3-9]\\.")
add_test(NAME docs.first_walk_cpp COMMAND first_walk_cpp)
set_tests_properties(docs.first_walk_cpp PROPERTIES PASS_REGULAR_EXPRESSION " 6.00 s  hip at x [3-9]\\.")
