# Installs the build tree into a scratch prefix, then configures, builds and runs
# tests/install/consumer against it, and checks the installed CLI and its heads.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
# The consumer is built with the same compiler flags as the installed libraries
# (the asan preset's static libraries need the sanitizer runtime at link time).
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/build
  -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "consumer printed: ${out}")
if(rc)
  message(FATAL_ERROR "the consumer failed: ${rc}")
endif()
if(NOT EXISTS ${WORK_DIR}/prefix/bin/palpebra)
  message(FATAL_ERROR "the CLI was not installed to bin/palpebra")
endif()
# The shipped scanned head installs with the CLI, with its licence, and is the
# installed CLI's default head (issue #18): `info --json` has the kit's 26,719 vertices.
foreach(f ict-facekit.glb ICT-FaceKit-LICENSE README.md)
  if(NOT EXISTS ${WORK_DIR}/prefix/share/palpebra/heads/${f})
    message(FATAL_ERROR "share/palpebra/heads/${f} was not installed")
  endif()
endforeach()
execute_process(COMMAND ${WORK_DIR}/prefix/bin/palpebra info --json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "the installed `palpebra info --json` failed (${rc}): ${err}")
endif()
string(JSON vertices GET "${out}" vertices)
if(NOT vertices EQUAL 26719)
  message(FATAL_ERROR "the installed CLI's default head has ${vertices} vertices, expected the scanned head's 26719")
endif()
