# One GoogleTest executable per area; each test file states the anatomy,
# equation or contract it checks.
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the shared assets are (ICT-FaceKit); tests that need them skip when absent.
get_filename_component(PALPEBRA_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

function(palpebra_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${area})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target} PRIVATE
    PALPEBRA_SHARED_DIR="${PALPEBRA_SHARED_DIR}"
    PALPEBRA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PALPEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PALPEBRA_BINARY_DIR="${PROJECT_BINARY_DIR}"
    PALPEBRA_CLI="$<TARGET_FILE:palpebra_cli>")
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  palpebra_warnings(${target})
  set(properties LABELS ${area})
  if(DEFINED PALPEBRA_TEST_TIMEOUT_${area})
    list(APPEND properties TIMEOUT ${PALPEBRA_TEST_TIMEOUT_${area}})
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

palpebra_test_area(geometry palpebra)
palpebra_test_area(eyes palpebra)
palpebra_test_area(head palpebra)
palpebra_test_area(muscles palpebra)
# test_lids also checks the bench baselines (bench/baselines).
palpebra_test_area(lids palpebra palpebra_bench_baselines)
palpebra_test_area(expressions palpebra_io)
palpebra_test_area(behaviour palpebra)
palpebra_test_area(evaluation palpebra)
# The ARKit shape set, its linear-blend error and clearance (src/shapes).
palpebra_test_area(shapes palpebra)
palpebra_test_area(io palpebra_io)
# The CLI tests read back the PNGs the commands write (palpebra/render/image.hpp).
palpebra_test_area(cli palpebra_io palpebra_render)
# ... and the CLI's progress bar (apps/palpebra/progress_bar.cpp), compiled in.
if(TARGET test_cli)
  target_sources(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/apps/palpebra/progress_bar.cpp)
  # ... and the demo's frame layout and script (tests/cli/demo_layout_test.cpp).
  target_sources(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/apps/palpebra/demo_frame.cpp
                                  ${PROJECT_SOURCE_DIR}/apps/palpebra/demo_script.cpp)
  target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/apps/palpebra)
endif()
# The fuzz targets' bodies (fuzz/<format>.cpp) replay found crashes and seeds in the normal suites.
palpebra_test_area(fuzz palpebra_io)
# The soak (an hour of behaviour, 216,000 poses; 3 minutes under ASan): its own
# executable and label (ctest -L soak / -LE soak) and a longer timeout.
set(PALPEBRA_TEST_TIMEOUT_soak 3000)
palpebra_test_area(soak palpebra)
if(TARGET test_fuzz)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
  target_sources(test_fuzz PRIVATE ${fuzz_sources})
  target_include_directories(test_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  target_compile_definitions(test_fuzz PRIVATE PALPEBRA_FUZZ_NO_MAIN)
endif()
if(TARGET palpebra_render)
  palpebra_test_area(render palpebra_render palpebra_io)
endif()
add_subdirectory(install)

# The viewer runs headless under Xvfb: N frames, a screenshot, exit 0.
if(TARGET palpebra_viewer)
  find_program(PALPEBRA_XVFB_RUN xvfb-run)
  if(PALPEBRA_XVFB_RUN)
    add_test(NAME viewer_scripted_screenshot
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${PALPEBRA_XVFB_RUN} -DVIEWER=$<TARGET_FILE:palpebra_viewer>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_screenshot.png
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/render/run_viewer.cmake)
    set_tests_properties(viewer_scripted_screenshot PROPERTIES LABELS render TIMEOUT 300)
    add_test(NAME viewer_bad_head_is_an_error
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${PALPEBRA_XVFB_RUN} -DVIEWER=$<TARGET_FILE:palpebra_viewer>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_bad_head.png
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/render/run_viewer_bad_head.cmake)
    set_tests_properties(viewer_bad_head_is_an_error PROPERTIES LABELS render TIMEOUT 120)
    add_test(NAME viewer_rig_file
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${PALPEBRA_XVFB_RUN} -DVIEWER=$<TARGET_FILE:palpebra_viewer>
                     -DCLI=$<TARGET_FILE:palpebra_cli> -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer_rig
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/render/run_viewer_rig.cmake)
    set_tests_properties(viewer_rig_file PROPERTIES LABELS render TIMEOUT 300)
    add_test(NAME viewer_expression_screenshot
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${PALPEBRA_XVFB_RUN} -DVIEWER=$<TARGET_FILE:palpebra_viewer>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_expression.png
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/render/run_viewer_expression.cmake)
    set_tests_properties(viewer_expression_screenshot PROPERTIES LABELS render TIMEOUT 300)
    # Third-party, documented (README, "Sanitizers"): glfwTerminate closes the
    # X display, on which libglvnd unloads Mesa's GLX driver; memory that the
    # driver's globals still held then looks leaked, from a module that is
    # gone, so LeakSanitizer can name no frame and no suppression can match.
    # (With dlclose made a no-op by a preload, the same runs report no leak.)
    # Leak checking is off for the viewer's processes only; ASan and UBSan
    # stay on.
    set_tests_properties(viewer_scripted_screenshot viewer_bad_head_is_an_error viewer_expression_screenshot viewer_rig_file
                         PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  else()
    message(STATUS "xvfb-run not found: the viewer test is skipped")
  endif()
endif()
# The dataset's sampling and label geometry (src/dataset), and `palpebra dataset` end to end.
if(TARGET palpebra_render)
  find_package(nlohmann_json 3 REQUIRED)
  palpebra_test_area(dataset palpebra palpebra_render palpebra_io nlohmann_json::nlohmann_json)
endif()
# A real single-node Slurm cluster runs `palpebra dataset` as a job array
# (deploy/slurm/dataset.sbatch): it skips (77) without Slurm, and fails then
# under PALPEBRA_REQUIRE_SLURM=1 (scripts/test.sh).
add_test(NAME slurm_dataset_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_dataset_test.sh $<TARGET_FILE:palpebra_cli>
                 ${PROJECT_SOURCE_DIR}/deploy/slurm/dataset.sbatch)
set_tests_properties(slurm_dataset_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 300)
# The shape of the Kubernetes manifest, the Containerfile and the sbatch script
# (tests/deploy; Debian's python3 with python3-yaml, else it skips with 77).
find_program(PALPEBRA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PALPEBRA_SYSTEM_PYTHON)
  find_program(PALPEBRA_SYSTEM_PYTHON python3)
endif()
if(PALPEBRA_SYSTEM_PYTHON)
  add_test(NAME deploy_recipes_shape
           COMMAND ${PALPEBRA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/deploy/deploy_shape_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(deploy_recipes_shape PROPERTIES LABELS deploy SKIP_RETURN_CODE 77 TIMEOUT 60)
  add_test(NAME dataset_python_example
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy/python_example_test.sh $<TARGET_FILE:palpebra_cli>
                   ${PALPEBRA_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR})
  set_tests_properties(dataset_python_example PROPERTIES LABELS deploy SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# Blender (Debian's 3.4, headless) imports `palpebra shapes`' .glb and OBJ
# folder and checks the shape keys (tests/blender/check_shapes.py). Skipped
# (exit 77) without Blender unless PALPEBRA_REQUIRE_BLENDER=1 (scripts/test.sh).
add_test(NAME shapes_blender
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender_test.sh $<TARGET_FILE:palpebra_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(shapes_blender PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 300)
