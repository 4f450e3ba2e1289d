// One labelled frame of `palpebra dataset` (dataset_frame.hpp).
#include "dataset_frame.hpp"

#include <cmath>
#include <initializer_list>

#include "palpebra/expressions/action_unit.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/frame_upload.hpp"
#include "palpebra/render/image.hpp"
#include "palpebra/render/lighting.hpp"
#include "palpebra/render/mask_label.hpp"

namespace palpebra::cli {

using nlohmann::ordered_json;
using render::MaskLabel;

double rounded(double x, int decimals) {
  const double s = std::pow(10.0, decimals);
  const double r = std::round(x * s) / s;
  return r == 0 ? 0.0 : r;  // no "-0.0"
}

namespace {

ordered_json vec_json(const Eigen::VectorXd& v, int decimals = 4) {
  ordered_json a = ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(rounded(v[i], decimals));
  return a;
}
ordered_json mat_json(const Eigen::Matrix3d& m) {
  ordered_json a = ordered_json::array();
  for (int r = 0; r < 3; ++r) a.push_back(vec_json(m.row(r).transpose(), 8));
  return a;
}

template <size_t N>
ordered_json landmarks_json(const std::array<dataset::Landmark, N>& ls) {
  ordered_json px = ordered_json::array(), head = ordered_json::array(), cam = ordered_json::array(),
               vis = ordered_json::array();
  for (const dataset::Landmark& l : ls) {
    px.push_back(vec_json(l.px));
    head.push_back(vec_json(l.head_mm));
    cam.push_back(vec_json(l.camera_mm));
    vis.push_back(l.visible);
  }
  ordered_json j;
  j["px"] = px;
  j["head_mm"] = head;
  j["camera_mm"] = cam;
  j["visible"] = vis;
  return j;
}

ordered_json point_json(const dataset::Landmark& l, bool with_visibility = true) {
  ordered_json j;
  j["px"] = vec_json(l.px);
  j["head_mm"] = vec_json(l.head_mm);
  j["camera_mm"] = vec_json(l.camera_mm);
  if (with_visibility) j["visible"] = l.visible;
  return j;
}

// Whether any pixel of the 3 x 3 block about px has one of `labels`.
bool label_near(const render::Image& mask, const Eigen::Vector2d& px, std::initializer_list<MaskLabel> labels) {
  const int x0 = int(std::floor(px.x())), y0 = int(std::floor(px.y()));
  for (int y = y0 - 1; y <= y0 + 1; ++y)
    for (int x = x0 - 1; x <= x0 + 1; ++x) {
      if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) continue;
      for (MaskLabel l : labels)
        if (mask.at(x, y) == uint8_t(l)) return true;
    }
  return false;
}

// Points on the globe that the geometry calls visible but the mask shows
// covered (by the nose, a lash, the other lid) are not visible.
void refine_with_mask(dataset::EyeLabels& eye, const render::Image& mask) {
  for (dataset::Landmark& l : eye.iris)
    l.visible = l.visible && label_near(mask, l.px, {MaskLabel::sclera, MaskLabel::iris, MaskLabel::pupil});
  for (dataset::Landmark& l : eye.pupil) l.visible = l.visible && label_near(mask, l.px, {MaskLabel::iris, MaskLabel::pupil});
  eye.pupil_centre.visible = eye.pupil_centre.visible && label_near(mask, eye.pupil_centre.px, {MaskLabel::pupil});
}

dataset::CameraPose pose_of(const render::Camera& c) {
  return {c.position.cast<double>(), c.target.cast<double>(), c.up.cast<double>(), double(c.fov_y_deg)};
}

}  // namespace

ordered_json eye_labels_json(const dataset::EyeLabels& e) {
  ordered_json j;
  ordered_json g;
  g["head"] = vec_json(e.gaze.head, 6);
  g["camera"] = vec_json(e.gaze.camera, 6);
  g["yaw_head_deg"] = rounded(e.gaze.yaw_head_deg);
  g["pitch_head_deg"] = rounded(e.gaze.pitch_head_deg);
  g["yaw_camera_deg"] = rounded(e.gaze.yaw_camera_deg);
  g["pitch_camera_deg"] = rounded(e.gaze.pitch_camera_deg);
  j["gaze"] = g;
  j["eyeball_centre"] = point_json(e.eyeball_centre, false);
  j["cornea_centre"] = point_json(e.cornea_centre, false);
  j["iris_radius_mm"] = rounded(e.iris_radius_mm);
  j["pupil_diameter_mm"] = rounded(2 * e.pupil_radius_mm);
  j["fissure_area_px"] = rounded(e.fissure_area_px, 2);
  ordered_json l;
  l["upper_lid"] = landmarks_json(e.upper);
  l["lower_lid"] = landmarks_json(e.lower);
  l["iris"] = landmarks_json(e.iris);
  l["pupil"] = landmarks_json(e.pupil);
  l["pupil_centre"] = point_json(e.pupil_centre);
  l["medial_canthus"] = point_json(e.medial_canthus);
  l["lateral_canthus"] = point_json(e.lateral_canthus);
  l["caruncle"] = point_json(e.caruncle);
  l["caruncle"]["from_mesh"] = e.caruncle_from_mesh;
  j["landmarks"] = l;
  return j;
}

ordered_json camera_json(const dataset::PinholeCamera& c, const dataset::CameraPose& pose) {
  ordered_json j;
  j["width_px"] = c.width;
  j["height_px"] = c.height;
  j["fx_px"] = rounded(c.fx, 6);
  j["fy_px"] = rounded(c.fy, 6);
  j["cx_px"] = rounded(c.cx, 6);
  j["cy_px"] = rounded(c.cy, 6);
  j["K"] = {{rounded(c.fx, 6), 0.0, rounded(c.cx, 6)}, {0.0, rounded(c.fy, 6), rounded(c.cy, 6)}, {0.0, 0.0, 1.0}};
  j["fov_y_deg"] = rounded(pose.fov_y_deg, 6);
  j["R"] = mat_json(c.R);
  j["t_mm"] = vec_json(c.t, 6);
  j["rvec_rad"] = vec_json(dataset::rodrigues(c.R), 8);
  j["position_head_mm"] = vec_json(pose.position, 6);
  j["target_head_mm"] = vec_json(pose.target, 6);
  j["up_head"] = vec_json(pose.up, 8);
  return j;
}

ordered_json variation_json(const dataset::SampleVariation& v) {
  ordered_json j;
  j["gaze"] = {{"yaw_deg", rounded(v.gaze_yaw_deg)},
               {"pitch_deg", rounded(v.gaze_pitch_deg)},
               {"fixation_distance_mm", rounded(v.fixation_distance_mm)},
               {"fixation_from_eyes_mm", vec_json(v.fixation_mm)}};
  j["camera"] = {{"orbit_yaw_deg", rounded(v.camera.yaw_deg)},
                 {"orbit_pitch_deg", rounded(v.camera.pitch_deg)},
                 {"roll_deg", rounded(v.camera.roll_deg)},
                 {"distance_factor", rounded(v.camera.distance_factor, 6)},
                 {"fov_factor", rounded(v.camera.fov_factor, 6)},
                 {"target_offset_mm", vec_json(v.camera.target_offset_mm)}};
  const dataset::LightingVariation& l = v.lighting;
  j["lighting"] = {{"key_azimuth_deg", rounded(l.key_azimuth_deg)},
                   {"key_elevation_deg", rounded(l.key_elevation_deg)},
                   {"key_intensity", rounded(l.key_intensity)},
                   {"key_warmth", rounded(l.key_warmth)},
                   {"key_colour", vec_json(dataset::key_light_colour(l.key_warmth) * l.key_intensity)},
                   {"fill_intensity", rounded(l.fill_intensity)},
                   {"rim_intensity", rounded(l.rim_intensity)},
                   {"environment_top_srgb", vec_json(l.background_top)},
                   {"environment_bottom_srgb", vec_json(l.background_bottom)}};
  j["iris_colour_srgb"] = vec_json(v.iris_colour);
  j["skin_colour_srgb"] = vec_json(v.skin_colour);
  j["pupil_diameter_mm"] = rounded(v.pupil_diameter_mm);
  j["blink"] = rounded(v.blink);
  ordered_json aus = ordered_json::object();
  for (ActionUnit au : kAllActionUnits)
    aus["AU" + std::to_string(action_unit_number(au))] = {rounded(v.expression.at(au, Side::left)),
                                                          rounded(v.expression.at(au, Side::right))};
  j["action_units"] = aus;
  return j;
}

Result<LidState> FrameRenderer::still_state(const dataset::SampleVariation& v) {
  Result<LoadedHead*> h = heads_.get(size_t(v.head));
  if (!h) return h.error();
  const HeadRig& rig = (*h)->head.rig;
  const Vec3 mid = 0.5f * (rig.eyes[0].eyeball.centre + rig.eyes[1].eyeball.centre);
  LidState s;
  s.gaze = clamp_gaze(look_at(rig.eyeballs(), mid + v.fixation_mm.cast<float>()), GazeLimits{}, nullptr);
  s.blink = {v.blink, v.blink};
  s.expression = v.expression;
  return validate_lid_state(s);
}

Result<DatasetFrame> FrameRenderer::render(const dataset::SampleVariation& v, const LidState& state,
                                           const std::array<double, 2>& pupil_mm) {
  Result<LoadedHead*> got = heads_.get(size_t(v.head));
  if (!got) return got.error();
  LoadedHead& h = **got;
  const Mesh& rest = h.head.mesh;
  if (current_head_ != v.head) {
    // A new head: upload its rest mesh (the eye shading is measured at rest),
    // then pose it as every later frame is posed.
    posed_ = rest;
    if (Result<void> ok = renderer_.set_mesh(posed_, h.head.rig); !ok) return ok.error();
    current_head_ = v.head;
  } else {
    // Back to rest where the engine may write, so a frame never depends on the one before.
    for (uint32_t i : h.engine->touched_vertices()) {
      posed_.positions[i] = rest.positions[i];
      if (!rest.normals.empty()) posed_.normals[i] = rest.normals[i];
    }
  }
  if (Result<void> ok = render::upload_frame(renderer_, *h.engine, state, posed_); !ok) return ok.error();

  render::Look look;
  look.iris_colour = v.iris_colour.cast<float>();
  look.skin_colour = v.skin_colour.cast<float>();
  look.background_top = v.lighting.background_top.cast<float>();
  look.background_bottom = v.lighting.background_bottom.cast<float>();
  renderer_.set_look(look);
  const dataset::LightingVariation& l = v.lighting;
  renderer_.set_lighting(render::key_fill_rim(float(l.key_azimuth_deg), float(l.key_elevation_deg),
                                              (dataset::key_light_colour(l.key_warmth) * l.key_intensity).cast<float>(),
                                              float(l.fill_intensity), float(l.rim_intensity)));
  renderer_.set_pupil_diameters({float(pupil_mm[0]), float(pupil_mm[1])});
  const std::array<render::DrawnEye, 2> drawn = renderer_.drawn_eyes();

  const float aspect = float(renderer_.width()) / float(renderer_.height());
  Result<render::Camera> base = render::named_camera(camera_, rest, h.head.rig, aspect);
  if (!base) return base.error();
  const dataset::CameraPose pose = dataset::varied_camera(pose_of(*base), v.camera);
  render::Camera cam = *base;
  cam.position = pose.position.cast<float>();
  cam.target = pose.target.cast<float>();
  cam.up = pose.up.cast<float>();
  cam.fov_y_deg = float(pose.fov_y_deg);
  cam.near_mm = std::max(1.0f, base->near_mm * 0.8f * float(std::min(1.0, v.camera.distance_factor)));
  cam.far_mm = base->far_mm * 1.2f * float(std::max(1.0, v.camera.distance_factor));

  DatasetFrame out;
  const render::Image image = renderer_.render(cam);
  const render::Image mask = renderer_.render_mask(cam);
  out.camera = dataset::PinholeCamera::from_pose(pose, renderer_.width(), renderer_.height());
  for (int e = 0; e < 2; ++e) {
    // The iris shows where the sclera gives way to it: the renderer cuts the
    // sclera 0.05 mm inside the iris radius (shaders.cpp, both passes).
    const double iris_r = drawn[size_t(e)].iris_radius - 0.05;
    out.eyes[size_t(e)] = dataset::label_eye(posed_, h.head.rig, h.labels, Side(e), state.gaze.eye[size_t(e)], iris_r,
                                             drawn[size_t(e)].pupil_radius, out.camera);
    refine_with_mask(out.eyes[size_t(e)], mask);
  }
  Result<std::vector<uint8_t>> png = render::encode_png(image);
  if (!png) return png.error();
  out.image_png.assign(png->begin(), png->end());
  Result<std::vector<uint8_t>> mpng = render::encode_png(mask);
  if (!mpng) return mpng.error();
  out.mask_png.assign(mpng->begin(), mpng->end());

  ordered_json& j = out.labels;
  j["camera"] = camera_json(out.camera, pose);
  j["head_pose"] = {{"R", mat_json(out.camera.R)}, {"t_mm", vec_json(out.camera.t, 6)},
                    {"rvec_rad", vec_json(dataset::rodrigues(out.camera.R), 8)}};
  ordered_json lids;
  lids["blink"] = {rounded(state.blink[0]), rounded(state.blink[1])};
  lids["closure"] = {rounded(combined_blink(state.blink[0], state.expression.closure(Side::left))),
                     rounded(combined_blink(state.blink[1], state.expression.closure(Side::right)))};
  ordered_json lp = ordered_json::array();
  for (int e = 0; e < 2; ++e)
    lp.push_back({rounded(state.lid_pitch(Side(e), 0)), rounded(state.lid_pitch(Side(e), 1))});
  lids["lid_pitch_deg"] = lp;
  ordered_json aus = ordered_json::object();
  for (ActionUnit au : kAllActionUnits)
    aus["AU" + std::to_string(action_unit_number(au))] = {rounded(state.expression.at(au, Side::left)),
                                                          rounded(state.expression.at(au, Side::right))};
  lids["action_units"] = aus;
  j["lids"] = lids;
  j["eyes"] = {{"left", eye_labels_json(out.eyes[0])}, {"right", eye_labels_json(out.eyes[1])}};
  return out;
}

}  // namespace palpebra::cli
