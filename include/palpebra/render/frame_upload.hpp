// palpebra/render/frame_upload.hpp: one frame's pose -> upload -> gaze, as one call.
//
// Each frame a caller poses the head into its own mesh, sends the renderer what
// moved, and tells it where the eyes look (for the iris pattern, limbus and
// highlights). upload_frame does the three in that order:
//
//   Mesh posed = head.mesh;
//   auto engine = EyelidEngine::create(head, LidMethod::palpebra);
//   if (auto ok = render::upload_frame(*renderer, *engine, state, posed); ok) image = renderer->render(camera);
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/render/renderer.hpp"

namespace palpebra::render {

// What upload_frame sends.
enum class Upload {
  changed,     // the vertices the engine may write (Renderer::update_vertices)
  whole_mesh,  // the whole posed mesh with the engine's rig (Renderer::set_mesh), e.g. a first frame
};

// Poses `posed` (which starts as a copy of the engine's rest mesh, as
// EyelidEngine::pose wants) for `state` with `engine`, sends it to `renderer`
// as `upload` says, and sets the eyes' gaze to state.gaze. The errors are the
// renderer's.
Result<void> upload_frame(Renderer& renderer, const EyelidEngine& engine, const LidState& state, Mesh& posed,
                          Upload upload = Upload::changed);

// The same with the lids left at rest (a method whose engine is unavailable):
// only the globes of `head` turn to `gaze`. `eye_vertices` are both eyeballs'
// vertices, sorted (eyeball_vertices).
Result<void> upload_eyes_frame(Renderer& renderer, const Head& head, const Gaze& gaze, Mesh& posed,
                               std::span<const uint32_t> eye_vertices);

// Both eyeballs' vertices of `rig`, ascending without repeats: made once, for upload_eyes_frame.
std::vector<uint32_t> eyeball_vertices(const HeadRig& rig);

}  // namespace palpebra::render
