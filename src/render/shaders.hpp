// Internal: the GLSL 3.30 core sources of the renderer (shaders.cpp).
#pragma once

#include <string>

namespace palpebra::render::shaders {

// Mesh vertex shader body: a_position, a_normal, a_uv (locations 0, 1, 2).
extern const char* const mesh_vertex;
// The uniforms and shading functions both mesh stages share.
extern const char* const mesh_common;
// Shaded fragment shader body. The renderer compiles one program per
// ShadeKind and quality (mesh_source), so each program holds only its own
// branch (llvmpipe runs every branch of a shader whose choice it cannot see
// at compile time).
extern const char* const mesh_fragment;
// The full source of a mesh stage: "#version 330 core", the defines KIND
// (-1: the mask pass), HIGH (quality high) and VERTEX_LIT (fast quality's
// skin, lit per vertex), mesh_common, then the stage's body.
std::string mesh_source(int kind, bool high, bool vertex_stage);
// The lash cards' strand coverage (GLSL functions, no #version), shared by
// the shaded and the mask pass.
extern const char* const lash_strands;
// Mask fragment shader body (after "#version 330 core" and lash_strands): writes u_label / 255.
extern const char* const mask_fragment;
// Full-screen background gradient (no vertex attributes).
extern const char* const background_vertex;
extern const char* const background_fragment;

// KIND values shared with renderer.cpp.
enum ShadeKind : int {
  shade_skin = 0,
  shade_sclera = 1,
  shade_iris = 2,
  shade_pupil = 3,
  shade_cornea = 4,
  shade_lid_margin = 5,
  shade_lashes = 6,
  shade_other = 7,
  shade_wet_film = 8,
  shade_lash_card = 9,
  shade_kind_count = 10,
};

constexpr int kMarginSamples = 16;  // points per lid margin polyline in the uniforms

}  // namespace palpebra::render::shaders
