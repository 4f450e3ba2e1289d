# Contract (viewer, expressions): `palpebra-viewer --emotion surprise --au 7R:0.5
# --frames 10 --screenshot F` exits 0 and writes the PNG; an unknown AU exits
# non-zero naming it and listing the supported ones.
file(REMOVE ${OUT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" ${VIEWER} --head builtin --emotion surprise:0.8 --au 7R:0.5
                        --frames 10 --screenshot ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "viewer with an expression exited with ${rc}\n${out}\n${err}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "viewer wrote no screenshot ${OUT}")
endif()
file(READ ${OUT} header LIMIT 8 HEX)
if(NOT header STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "${OUT} is not a PNG (${header})")
endif()
execute_process(COMMAND ${VIEWER} --head builtin --au 3:1 --frames 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "viewer accepted --au 3:1")
endif()
string(FIND "${err}" "unknown AU 3; supported AUs: 1, 2, 4, 5, 6, 7, 9, 43, 45, 46" at)
if(at EQUAL -1)
  message(FATAL_ERROR "viewer --au 3:1: expected an error naming the AU, got:\n${err}")
endif()
message(STATUS "viewer with an expression: ok")
