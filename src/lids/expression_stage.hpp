// Private to src/lids: the expression stage of the eyelid engine (see
// docs/expressions.md).
//   - The lid action units (AU5, AU7, AU6's lower lid) add contractions to the
//     gaze-driven lid muscles (thesis eq. 3.10 + the AU), clamped to the
//     muscle's anatomical limit (lid_actions.hpp).
//   - The closures (AU43/45/46) combine with the behaviour's blink.
//   - The skin action units (AU1, AU2, AU4, AU6, AU9) add their precomputed
//     muscle fields (expression_field.hpp) to the lid-posed skin, faded out
//     toward the lid margins, after the blink and before the globe contact.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "palpebra/expressions/expression_field.hpp"
#include "palpebra/expressions/expression_state.hpp"
#include "palpebra/expressions/face_muscles.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/lids/lid_regions.hpp"

namespace palpebra::detail {

struct EngineData;
struct EyeDrive;
using SkinIntensities = std::array<float, kSkinChannelCount>;

// The skin vertices one eye's pose writes for the expression.
struct ExpressionEye {
  std::vector<uint32_t> vertices;
  std::vector<uint8_t> in_lids;  // 1: the lid stage wrote it this frame (add to it), 0: start from rest
  std::vector<std::array<Vec3, kSkinChannelCount>> unit;  // field × fade toward the margin (mm per unit intensity)
  std::vector<uint32_t> rest_only;  // entries with in_lids 0: reset to rest when there is no expression
};

// Per eye: the contraction each lid AU adds at intensity 1 (method's unit), and
// the limits of each lid muscle under expression.
struct LidExpressionDrive {
  double au5_upper = 0, au7_upper = 0, au7_lower = 0, au6_lower = 0;
  double upper_min = 0, upper_max = 0, lower_min = 0, lower_max = 0;  // offsets from the primary-gaze contraction
  double k_primary_upper = 0, k_primary_lower = 0;
};

struct ExpressionStage {
  std::string unavailable;  // empty when the skin muscles are placed; else why not
  FaceMuscles muscles;
  std::array<ExpressionEye, 2> eyes;
  std::array<LidExpressionDrive, 2> lids;
  std::vector<uint32_t> vertices;  // all the stage writes, sorted
  NormalUpdate normals;            // lids ∪ expression vertices (used while an expression is on)
  std::vector<uint32_t> normals_outside_lids;
  std::vector<uint32_t> touched_without;  // what pose() may write with no expression (eyeballs, lids), sorted  // refreshed by `normals` but not by the lids' own update
};

// Fade of the skin field at a lid-region vertex: 0 inside the tarsal region
// (the lid muscles own it), 1 beyond 0.7 of the falloff band, C1 between.
float expression_fade(float band);
// Per mesh vertex, the fade for eye e's lid region (−1 outside it), recorded
// from the full regions before the engine drops still vertices.
void record_expression_fade(const LidRegions& regions, std::vector<float>& fade_of_vertex, size_t vertex_count);
// Places the muscles and splits their field between the eyes.
void build_expression_stage(const Head& head, EngineData& data, const std::array<std::vector<float>, 2>& fade_of_vertex);
// Solves the lid AUs' contractions on the head (needs the tables).
void solve_expression_lids(const Head& head, EngineData& data);
// Adds the expression to one eye's drive (contractions, blink, skin intensities).
void drive_expression(const ExpressionStage& stage, int eye, const Expression& x, const SkinIntensities& skin,
                      EyeDrive& drive);
// The skin stage of one eye: rest or lid-posed position + Σ intensity · field.
void apply_expression_skin(const ExpressionEye& eye, const SkinIntensities& w, const Mesh& rest, Mesh& out);
// No expression: the normals only the expression's update refreshes back to rest.
void reset_expression_normals(const ExpressionStage& stage, const Mesh& rest, Mesh& out);
// No expression: the stage's vertices outside the lids back to rest (positions, normals).
void reset_expression_skin(const ExpressionEye& eye, const Mesh& rest, Mesh& out);

}  // namespace palpebra::detail
