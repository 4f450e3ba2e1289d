// palpebra/io/shapes_glb.hpp: a head and its eye shape set as a binary glTF
// (.glb) that rigging tools and runtimes load as blendshapes.
//
// Layout of the file (metres, glTF's own unit; palpebra's mm scaled by 0.001):
//   node "palpebra"   the root, holding:
//   node "head"       every part of the head that is not an eyeball, one
//                     primitive (and material, named as the part) per part,
//                     with the shapes as POSITION morph targets stored as sparse
//                     accessors (only the vertices that move); target names in
//                     mesh.extras.targetNames, exactly ARKit's (eyeBlinkLeft...)
//   node "eye_left"   each eyeball, a separate node whose translation is the
//   node "eye_right"  eye's centre (its centre of rotation) and whose mesh is
//                     relative to it, so a runtime turns the eye by the node
// Vertices are split where a vertex has several uvs (Mesh::corner_uvs), as
// glTF needs one uv per vertex; each copy carries its vertex's deltas, so the
// targets follow the split. The head mesh's extras.palpebra records the set,
// the angle of each look shape, the method, the calibration and palpebra's
// version (ShapesFileInfo). Materials are the parts', named as they are, with
// the input's own parameters and textures where ShapesFileInfo has them. The file passes the Khronos glTF Validator with no
// errors or warnings.
#pragma once

#include <filesystem>
#include <string>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/io/mesh_materials.hpp"
#include "palpebra/shapes/eye_shape_set.hpp"

namespace palpebra::io {

struct ShapesFileInfo {
  std::string method;       // the lid method the shapes were made with
  std::string calibration;  // where its tables came from ("thesis", "physiological", a file)
  std::string version = "0.1.0";
  // The mesh's uvs have their v axis up (OBJ's convention): written as 1 − v
  // (glTF's v points down). glTF heads' uvs are glTF's already.
  bool flip_v = false;
  // The input's materials (io/mesh_materials.hpp): a part whose name matches
  // one gets its colour, alpha, sidedness and textures (embedded as they were
  // encoded); other parts get a base colour by kind.
  std::vector<SourceMaterial> materials;
};

// The file's bytes. Fails on an invalid mesh or a shape out of range.
Result<std::string> encode_shapes_glb(const Head& head, const EyeShapeSet& set, const ShapesFileInfo& info);
// encode_shapes_glb written atomically (no partial file on any failure).
Result<void> write_shapes_glb(const std::filesystem::path& path, const Head& head, const EyeShapeSet& set,
                              const ShapesFileInfo& info);

}  // namespace palpebra::io
