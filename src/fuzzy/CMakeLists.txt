fuzzygait_add_layer(fuzzy)
# The Takagi-Sugeno path's shape loops are selects over columns; GCC vectorizes them only when it may assume
# that floating-point comparisons raise no trap (no result changes: the library never reads the FP flags).
# Not fast_path.cpp: there the option made GCC's code for the walk controllers slower. No straight-line
# (SLP) vectorization: it would read degrees just stored one by one with wider loads, which the processor
# cannot forward from the stores (a stall on every evaluation).
set_source_files_properties(sugeno_path.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-tree-slp-vectorize")
