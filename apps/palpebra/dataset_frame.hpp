// One labelled frame of `palpebra dataset`: pose a head for a state, light and
// colour it for the sample's variation, render the image and the mask with one
// reused renderer, and label both eyes (palpebra/dataset/eye_landmarks.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "dataset_heads.hpp"
#include "palpebra/dataset/pinhole_camera.hpp"
#include "palpebra/dataset/sample_variation.hpp"
#include "palpebra/render/renderer.hpp"

namespace palpebra::cli {

struct DatasetFrame {
  std::string image_png, mask_png;  // encoded PNG bytes
  nlohmann::ordered_json labels;    // camera, head pose, lids, pupils, eyes (docs/dataset.md)
  std::array<dataset::EyeLabels, 2> eyes;
  dataset::PinholeCamera camera;
};

class FrameRenderer {
 public:
  FrameRenderer(render::Renderer& renderer, HeadCache& heads, std::string camera)
      : renderer_(renderer), heads_(heads), camera_(std::move(camera)) {}
  // The frame of head `v.head` in `state` (gaze, blink, lid pitch, expression)
  // with pupils of `pupil_mm` (each kept at least the head's own pupil).
  Result<DatasetFrame> render(const dataset::SampleVariation& v, const LidState& state,
                              const std::array<double, 2>& pupil_mm);
  // The state a still sample poses: gaze at its fixation point, its blink and AUs.
  Result<LidState> still_state(const dataset::SampleVariation& v);

 private:
  render::Renderer& renderer_;
  HeadCache& heads_;
  std::string camera_;
  int current_head_ = -1;
  Mesh posed_;
};

// The label JSON of one eye: landmarks as {px, head_mm, camera_mm, visible} arrays.
nlohmann::ordered_json eye_labels_json(const dataset::EyeLabels& eye);
nlohmann::ordered_json camera_json(const dataset::PinholeCamera& camera, const dataset::CameraPose& pose);
nlohmann::ordered_json variation_json(const dataset::SampleVariation& v);
// x rounded to `decimals` places (smaller, stable records).
double rounded(double x, int decimals = 4);

}  // namespace palpebra::cli
