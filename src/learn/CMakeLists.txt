find_package(Eigen3 3.3 REQUIRED NO_MODULE)
fuzzygait_add_layer(learn DEPENDS fuzzy LIBS Eigen3::Eigen)
# gram.cpp, bell_rows.cpp and batch.cpp pick AVX-512, AVX2 or plain code at run time; without contraction into FMA
# (which only the AVX-512 path could do) all three round alike, so training gives the same bits on every x86-64.
# Not link-time optimized: GCC 12's LTO takes each function's target_clones versions for an ODR violation
# (-Wodr), and the sample loops gain nothing from inlining across files.
set_source_files_properties(gram.cpp bell_rows.cpp batch.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-lto")
