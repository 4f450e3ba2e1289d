cmake_minimum_required(VERSION 3.25)
project(palpebra VERSION 0.1.0 DESCRIPTION "Eyelids that follow the eyes" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PALPEBRA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PALPEBRA_BUILD_VIEWER "Build the GLFW + Dear ImGui viewer" ON)
option(PALPEBRA_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(PALPEBRA_BUILD_FUZZ "Build the libFuzzer targets (clang; the `fuzz` preset)" OFF)

include(GNUInstallDirs)
include(cmake/palpebra_warnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# --- core library: pure computation (geometry, eyes, head, auto_rig, builtin_head, muscles, lids, expressions,
# behaviour, evaluation, dataset)
file(GLOB PALPEBRA_CORE_SOURCES CONFIGURE_DEPENDS
  src/geometry/*.cpp src/eyes/*.cpp src/head/*.cpp src/auto_rig/*.cpp src/builtin_head/*.cpp src/muscles/*.cpp
  src/lids/*.cpp src/behaviour/*.cpp
  src/expressions/*.cpp src/evaluation/*.cpp src/dataset/*.cpp src/shapes/*.cpp)
add_library(palpebra ${PALPEBRA_CORE_SOURCES})
add_library(palpebra::palpebra ALIAS palpebra)
target_include_directories(palpebra PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(palpebra PUBLIC Eigen3::Eigen)
palpebra_warnings(palpebra)
# Reproducible bits on every compiler and CPU (the seeded behaviour engine):
# never fuse a*b+c into one rounding (GCC in ISO mode already does not; Clang
# and FMA-capable CPUs otherwise might).
target_compile_options(palpebra PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
# The per-frame kernels' loops vectorise only when sqrt needs no errno check and
# a guarded division or square root may be computed for every lane and then
# selected (palpebra never reads errno nor traps on floating-point exceptions;
# the results are the same IEEE operations, bit for bit).
set_source_files_properties(src/lids/lid_pose_kernel.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-fno-math-errno;-fno-trapping-math>")
set_target_properties(palpebra PROPERTIES EXPORT_NAME palpebra POSITION_INDEPENDENT_CODE ON)

# --- file formats: OBJ, glTF, CSV, JSON (on top of the core)
add_subdirectory(src/io)
# --- renderer: OpenGL 3.3 core, EGL headless (on top of the core)
add_subdirectory(src/render)
# --- the baselines `palpebra bench` and the benchmarks measure against (not installed)
add_subdirectory(bench/baselines)
# --- applications
add_subdirectory(apps/palpebra)
add_subdirectory(apps/make_ict_asset)
if(TARGET palpebra_render AND PALPEBRA_BUILD_VIEWER)
  add_subdirectory(apps/viewer)
endif()

if(PALPEBRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PALPEBRA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PALPEBRA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- install: library, headers, CLI and a CMake package config
include(CMakePackageConfigHelpers)
install(TARGETS palpebra palpebra_io EXPORT palpebraTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/palpebra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT palpebraTargets NAMESPACE palpebra:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/palpebra)
configure_package_config_file(cmake/palpebraConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/palpebraConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/palpebra)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/palpebraConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/palpebraConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/palpebraConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/palpebra)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
