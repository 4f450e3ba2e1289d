# Contract (viewer): `xvfb-run -a palpebra-viewer --frames 30 --screenshot F`, on
# the default head (the shipped scanned head, rigged on the fly),
# exits 0 and writes a PNG of the window's size (1280x720 by default).
file(REMOVE ${OUT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" ${VIEWER} --frames 30 --screenshot ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "viewer exited with ${rc}\n${out}\n${err}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "viewer wrote no screenshot ${OUT}")
endif()
# PNG header: 8-byte signature, IHDR length+type, then width and height (big endian).
file(READ ${OUT} header LIMIT 24 HEX)
string(SUBSTRING "${header}" 0 16 signature)
string(SUBSTRING "${header}" 32 8 width_hex)
string(SUBSTRING "${header}" 40 8 height_hex)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "${OUT} is not a PNG (${signature})")
endif()
math(EXPR width "0x${width_hex}")
math(EXPR height "0x${height_hex}")
if(NOT width EQUAL 1280 OR NOT height EQUAL 720)
  message(FATAL_ERROR "screenshot is ${width}x${height}, expected 1280x720")
endif()
message(STATUS "viewer screenshot ${width}x${height}")
