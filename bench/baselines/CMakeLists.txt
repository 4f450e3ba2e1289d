# palpebra_bench_baselines: what `palpebra bench` and the Google Benchmark suite
# measure the eyelid engine against (dense blendshapes, naive Waters). Not part
# of the installed library; tests/lids checks what the baselines compute.
add_library(palpebra_bench_baselines STATIC dense_blendshapes.cpp naive_waters.cpp)
target_include_directories(palpebra_bench_baselines PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(palpebra_bench_baselines PUBLIC palpebra)
palpebra_warnings(palpebra_bench_baselines)
