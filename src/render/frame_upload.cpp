// One frame's pose -> upload -> gaze (frame_upload.hpp).
#include "palpebra/render/frame_upload.hpp"

#include <algorithm>

#include "palpebra/eyes/eye_pose.hpp"

namespace palpebra::render {

Result<void> upload_frame(Renderer& renderer, const EyelidEngine& engine, const LidState& state, Mesh& posed,
                          Upload upload) {
  engine.pose(state, posed);
  if (upload == Upload::whole_mesh) {
    if (Result<void> ok = renderer.set_mesh(posed, engine.head().rig); !ok) return ok.error();
  } else if (Result<void> ok = renderer.update_vertices(posed, engine.touched_vertices()); !ok) {
    return ok.error();
  }
  renderer.set_eye_gaze(state.gaze);
  return {};
}

Result<void> upload_eyes_frame(Renderer& renderer, const Head& head, const Gaze& gaze, Mesh& posed,
                               std::span<const uint32_t> eye_vertices) {
  pose_eyeballs(head.mesh, head.rig.eyeballs(), gaze, posed);
  if (Result<void> ok = renderer.update_vertices(posed, eye_vertices); !ok) return ok.error();
  renderer.set_eye_gaze(gaze);
  return {};
}

std::vector<uint32_t> eyeball_vertices(const HeadRig& rig) {
  std::vector<uint32_t> v = rig.eyes[0].eyeball.vertices;
  v.insert(v.end(), rig.eyes[1].eyeball.vertices.begin(), rig.eyes[1].eyeball.vertices.end());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace palpebra::render
