add_subdirectory(floquet)
if(FLOQUET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
