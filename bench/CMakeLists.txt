# Google Benchmark suite (speed is shown as ratios against baselines in the same run).
# bench_cases.cpp holds the case bodies, shared with `palpebra bench`.
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
file(GLOB PALPEBRA_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
if(NOT TARGET palpebra_render)
  # the renderer benchmark needs the renderer
  list(FILTER PALPEBRA_BENCH_SOURCES EXCLUDE REGEX "render_bench\\.cpp$")
endif()
if(PALPEBRA_BENCH_SOURCES)
  add_executable(palpebra_benchmarks ${PALPEBRA_BENCH_SOURCES})
  target_link_libraries(palpebra_benchmarks PRIVATE palpebra palpebra_io palpebra_bench_baselines benchmark::benchmark benchmark::benchmark_main
                        Threads::Threads)
  if(TARGET palpebra_render)
    target_link_libraries(palpebra_benchmarks PRIVATE palpebra_render)
  endif()
  palpebra_warnings(palpebra_benchmarks)
endif()
