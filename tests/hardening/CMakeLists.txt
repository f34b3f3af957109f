# Hardening: malformed-file corpora and bad arguments through the real command line, determinism and a
# one-hour walk. The suite runs both normally and under the sanitizers (scripts/test.sh).
fuzzygait_add_test(test_hardening
  SOURCES bad_fll_test.cpp bad_bvh_test.cpp bad_scene_test.cpp bad_walk_folder_test.cpp bad_arguments_test.cpp
          no_rule_fires_test.cpp determinism_test.cpp long_walk_test.cpp atomic_output_test.cpp
  LIBS fuzzygait_gait fuzzygait_motion fuzzygait_world fuzzygait_body fuzzygait_fuzzy)
