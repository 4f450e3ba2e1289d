# libFuzzer targets, one per input format (see fuzz/README.md). Built by the
# `fuzz` preset only (clang; the libraries with -fsanitize=fuzzer-no-link,
# address,undefined, the targets linked with -fsanitize=fuzzer).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PALPEBRA_BUILD_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset")
endif()
set(PALPEBRA_FUZZ_FORMATS obj gltf rig_json calibration_json calibration_csv behaviour_toml behaviour_json gaze_csv
    livelink_csv)
set(PALPEBRA_FUZZ_FORMATS ${PALPEBRA_FUZZ_FORMATS} PARENT_SCOPE)
add_custom_target(fuzz_all)
foreach(format ${PALPEBRA_FUZZ_FORMATS})
  add_executable(fuzz_${format} ${format}.cpp)
  target_link_libraries(fuzz_${format} PRIVATE palpebra_io palpebra)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${format} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(fuzz_${format} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  palpebra_warnings(fuzz_${format})
  add_dependencies(fuzz_all fuzz_${format})
endforeach()
