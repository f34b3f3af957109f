fuzzygait_add_layer(fuzzy)
# The flat paths' shape loops are selects over columns; GCC vectorizes them only when it may assume that
# floating-point comparisons raise no trap (no result changes: the library never reads the FP flags).
set_source_files_properties(fast_path.cpp sugeno_path.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
