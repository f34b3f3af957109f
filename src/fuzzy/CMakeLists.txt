# mvec: glibc's vector math (sin over many rows at once, sugeno_rows.cpp).
fuzzygait_add_layer(fuzzy LIBS mvec)
# The Takagi-Sugeno path's shape loops are selects over columns; GCC vectorizes them only when it may assume
# that floating-point comparisons raise no trap (no result changes: the library never reads the FP flags).
# Not fast_path.cpp: there the option made GCC's code for the walk controllers slower. No straight-line
# (SLP) vectorization: it would read degrees just stored one by one with wider loads, which the processor
# cannot forward from the stores (a stall on every evaluation).
set_source_files_properties(sugeno_path.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-tree-slp-vectorize")
# The Takagi-Sugeno path over blocks of rows: loops over the rows of a block, vectorized (and cloned for
# AVX-512 and AVX2) only without trapping comparisons and errno-setting square roots; without contraction
# into FMA, so that every clone rounds as the single-row path does (the same bits); lane copies stay vector moves.
# Its vector types (GCC vector extensions) never cross a function boundary: -Wno-psabi.
# Not link-time optimized: linked that way (GCC 12), its blocks ran 3-14x slower per row than compiled alone,
# below one row at a time on some engines: what these options and the AVX-512 / AVX2 versions give does not
# survive the link-time build. vector_path_guard (bench/) fails the test command when that comes back.
set(rows_options -fno-trapping-math -fno-math-errno -ffp-contract=off -fno-lto)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC alone turns lane-copy loops into memcpy/memset calls, and warns about the vector types' ABI.
  list(APPEND rows_options -fno-tree-loop-distribute-patterns -Wno-psabi)
endif()
set_source_files_properties(sugeno_rows.cpp PROPERTIES COMPILE_OPTIONS "${rows_options}")
