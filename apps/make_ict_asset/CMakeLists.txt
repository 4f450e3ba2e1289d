# The tool that makes assets/heads/ict-facekit.glb from the ICT-FaceKit's OBJs
# (scripts/make-ict-asset.sh); not installed.
add_executable(palpebra_make_ict_asset make_ict_asset.cpp)
set_target_properties(palpebra_make_ict_asset PROPERTIES OUTPUT_NAME palpebra-make-ict-asset
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(palpebra_make_ict_asset PRIVATE palpebra palpebra_io)
palpebra_warnings(palpebra_make_ict_asset)
