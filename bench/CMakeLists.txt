find_package(benchmark REQUIRED)
# Each benchmark target lives in its own bench/<name>.cmake, so that adding one touches no shared file.
file(GLOB bench_parts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach(part IN LISTS bench_parts)
  include("${part}")
endforeach()
