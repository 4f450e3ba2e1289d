# Contract (viewer, issue #7): `palpebra-viewer --head FILE --rig RIG` uses the
# rig written by `palpebra rig --out` (it says so) and exits 0 with a screenshot;
# a rig made for another mesh is a clear error naming the rig file and the
# field, a non-zero exit and no screenshot.
set(dir ${OUT_DIR})
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(head ${dir}/head.obj)
set(rig ${dir}/head.rig.json)
set(shot ${dir}/viewer_rig.png)
execute_process(COMMAND ${CLI} pose --head builtin --method eyeball-only --out ${head} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "palpebra pose --out failed (${rc}):\n${err}")
endif()
execute_process(COMMAND ${CLI} rig ${head} --out ${rig} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "palpebra rig failed (${rc}):\n${err}")
endif()

execute_process(COMMAND ${XVFB_RUN} -a ${VIEWER} --head ${head} --rig ${rig} --frames 5 --screenshot ${shot}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "viewer --rig exited with ${rc}\n${out}\n${err}")
endif()
if(NOT out MATCHES "rig from ${rig}")
  message(FATAL_ERROR "the viewer did not say it used the rig file:\n${out}")
endif()
if(NOT EXISTS ${shot})
  message(FATAL_ERROR "viewer --rig wrote no screenshot ${shot}")
endif()

# The same rig, declared for a mesh of another vertex count.
set(other ${dir}/other.rig.json)
file(READ ${rig} text)
string(REGEX REPLACE "\"vertices\": [0-9]+" "\"vertices\": 1234" text "${text}")
file(WRITE ${other} "${text}")
file(REMOVE ${shot})
execute_process(COMMAND ${XVFB_RUN} -a ${VIEWER} --head ${head} --rig ${other} --frames 2 --screenshot ${shot}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "viewer exited 0 with a rig for another mesh\n${out}\n${err}")
endif()
if(NOT err MATCHES "other.rig.json: mesh.vertices: the rig was made for a mesh of 1234 vertices")
  message(FATAL_ERROR "the error does not name the rig file and the field:\n${err}")
endif()
if(EXISTS ${shot})
  message(FATAL_ERROR "a screenshot was written despite the error")
endif()
message(STATUS "viewer --rig: ok; a rig for another mesh: ${err}")
