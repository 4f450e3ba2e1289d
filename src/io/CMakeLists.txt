# palpebra_io: loaders and writers on top of the core. Files live here, never in the core.
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tomlplusplus REQUIRED)
file(GLOB PALPEBRA_IO_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(palpebra_io ${PALPEBRA_IO_SOURCES})
add_library(palpebra::io ALIAS palpebra_io)
set_target_properties(palpebra_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_link_libraries(palpebra_io PUBLIC palpebra PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF tomlplusplus::tomlplusplus)
palpebra_warnings(palpebra_io)
# The shipped heads' last-resort folder: this source tree's assets/heads (palpebra/io/data_dir.hpp).
set_source_files_properties(data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS "PALPEBRA_SOURCE_HEADS_DIR=\"${PROJECT_SOURCE_DIR}/assets/heads\"")
# The build tree finds them beside its executables, as the installed tree does:
# build/<preset>/share/palpebra/heads (copied again whenever a file changes).
# (Guarded: scripts/make-ict-asset.sh builds the tool that makes the .glb.)
foreach(file ict-facekit.glb ICT-FaceKit-LICENSE README.md)
  if(EXISTS ${PROJECT_SOURCE_DIR}/assets/heads/${file})
    configure_file(${PROJECT_SOURCE_DIR}/assets/heads/${file} ${PROJECT_BINARY_DIR}/share/palpebra/heads/${file} COPYONLY)
  endif()
endforeach()
