# bench_learn: hybrid learning on Jang's benchmarks (Mackey-Glass 500 epochs); the numpy peer of the
# same algorithm is bench/anfis_numpy.py, run on the same data (data/learn/mackey-glass_*.fld).
if(TARGET fuzzygait_learn)
  add_executable(bench_learn ${CMAKE_CURRENT_LIST_DIR}/bench_learn.cpp)
  target_link_libraries(bench_learn PRIVATE fuzzygait_learn benchmark::benchmark)
  fuzzygait_target_defaults(bench_learn)
endif()
