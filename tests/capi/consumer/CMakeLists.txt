# A project outside fuzzygait's tree that uses its installed package, as a game engine plugin would.
cmake_minimum_required(VERSION 3.20)
project(fuzzygait_consumer LANGUAGES C CXX)
find_package(fuzzygait 0.1 REQUIRED)
add_executable(consumer_c consumer.c)
target_link_libraries(consumer_c PRIVATE fuzzygait::fuzzygait)
add_executable(consumer_cpp consumer.cpp)
target_compile_features(consumer_cpp PRIVATE cxx_std_20)
target_link_libraries(consumer_cpp PRIVATE fuzzygait::gait)
