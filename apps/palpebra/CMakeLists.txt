find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the dataset's files (sha256.cpp)
find_package(TBB REQUIRED)  # the export fit runs its chunks in parallel (parallel_tasks.cpp)
file(GLOB PALPEBRA_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
# `palpebra bench` shares its case bodies with the Google Benchmark suite.
list(APPEND PALPEBRA_CLI_SOURCES ${PROJECT_SOURCE_DIR}/bench/bench_cases.cpp)
add_executable(palpebra_cli ${PALPEBRA_CLI_SOURCES})
set_target_properties(palpebra_cli PROPERTIES OUTPUT_NAME palpebra RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(palpebra_cli PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(palpebra_cli PRIVATE palpebra palpebra_io palpebra_render palpebra_bench_baselines CLI11::CLI11 nlohmann_json::nlohmann_json
                      Threads::Threads TBB::tbb OpenSSL::Crypto)
palpebra_warnings(palpebra_cli)
install(TARGETS palpebra_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The shipped scanned head (the default head) and its licence: share/palpebra/heads,
# found beside the executable (palpebra/io/data_dir.hpp).
install(FILES ${PROJECT_SOURCE_DIR}/assets/heads/ict-facekit.glb ${PROJECT_SOURCE_DIR}/assets/heads/ICT-FaceKit-LICENSE
              ${PROJECT_SOURCE_DIR}/assets/heads/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/palpebra/heads)
