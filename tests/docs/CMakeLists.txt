# The commands the docs show, run on the built tree. Not in sanitized builds: the commands are the same
# binaries the suite already runs there, and a walk trained or fitted under the sanitizers takes minutes.
if(NOT FUZZYGAIT_SANITIZE)
  fuzzygait_add_test(test_docs SOURCES documented_commands.cpp documented_commands_test.cpp)
  add_dependencies(test_docs fuzzygait)
endif()
