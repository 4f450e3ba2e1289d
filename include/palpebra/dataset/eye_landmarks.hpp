// palpebra/dataset/eye_landmarks.hpp: the labels of one eye in a posed head, seen
// by a pinhole camera: landmarks in 3-D and 2-D with visibility, gaze vectors,
// eye and cornea centres.
//
// Landmarks (head frame mm; camera frame mm; pixels, pinhole_camera.hpp):
//   upper, lower      the lid margins' visible edge (EyeRig::visible_margin),
//                     16 points each spaced evenly by arc length, from the
//                     medial canthus ([0]) to the lateral canthus ([15])
//   iris              32 points on the limbus, the visible edge of the iris:
//                     the circle of radius iris_radius_mm (where the drawn sclera gives way
//                     to the iris) about the eye's
//                     turned optical axis where it meets the globe's surface,
//                     counter-clockwise from the eye's up as seen from the front
//   pupil_centre,     the pupil's centre and 32 points on its edge, a circle of
//   pupil             pupil_radius_mm on the iris, about the same axis
//   medial_canthus, lateral_canthus   the ends of the margins
//   caruncle          the centroid of the canthal tissue (PartKind::canthal)
//                     within 4 mm of the medial canthus at rest, posed; a head
//                     without any: the mean of the medial canthus and the
//                     margins' points 10 % along their arcs (caruncle_from_mesh false)
// Visibility (geometric): a point on the globe (iris, pupil) is visible when it
// is in the image, its surface faces the camera and its projection lies inside
// the palpebral fissure (the polygon of the projected visible margins), at
// least 0.25 px from its edge: closed lids leave no fissure, so nothing of the
// globe is visible. Lid points and canthi are visible when in the image and in
// front of the camera. The writer may demote points that the rendered mask
// shows covered (apps/palpebra/dataset_sample.cpp).
// Gaze: the line of sight (eye_gaze_direction) as a unit vector in the head
// frame (yaw = atan2(x, z), pitch = asin(y): + toward the head's left, + up) and
// in the camera frame (pitch = asin(-y), yaw = atan2(-x, -z): MPIIGaze's
// convention, (0, 0) looks straight into the camera).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "palpebra/dataset/pinhole_camera.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra::dataset {

struct Landmark {
  Vec3d head_mm = Vec3d::Zero();
  Vec3d camera_mm = Vec3d::Zero();
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  bool visible = false;
};

struct GazeLabel {
  Vec3d head = Vec3d::UnitZ(), camera = Vec3d::UnitZ();  // unit
  double yaw_head_deg = 0, pitch_head_deg = 0;
  double yaw_camera_deg = 0, pitch_camera_deg = 0;
};

constexpr int kMarginPoints = 16;
constexpr int kContourPoints = 32;

struct EyeLabels {
  Side side = Side::left;
  std::array<Landmark, kMarginPoints> upper, lower;
  std::array<Landmark, kContourPoints> iris, pupil;
  Landmark pupil_centre, medial_canthus, lateral_canthus, caruncle;
  bool caruncle_from_mesh = false;
  Landmark eyeball_centre, cornea_centre;  // visible: the centre's projection is in the image
  GazeLabel gaze;
  double iris_radius_mm = 0, pupil_radius_mm = 0;
  double fissure_area_px = 0;  // area of the projected fissure polygon
};

// What is fixed per head, found once on the rest mesh: per eye, its iris
// vertices (for the pupil's depth) and its caruncle vertices.
struct EyeLabelContext {
  std::array<std::vector<uint32_t>, 2> iris_vertices, caruncle_vertices;
};
EyeLabelContext make_eye_label_context(const Mesh& rest, const HeadRig& rig);

// Labels eye `side` of `posed` (the head posed for `gaze`), whose drawn iris
// and pupil radii are given (the renderer's: Renderer::drawn_eyes), seen by `camera`.
EyeLabels label_eye(const Mesh& posed, const HeadRig& rig, const EyeLabelContext& context, Side side,
                    const EyeAngles& gaze, double iris_radius_mm, double pupil_radius_mm,
                    const PinholeCamera& camera);

// Points spaced evenly by arc length along a polyline, both ends included.
std::vector<Vec3d> resample_polyline(const std::vector<Vec3d>& points, int count);

// Signed distance (px) from `p` to a closed polygon's boundary: positive inside
// (even-odd rule), negative outside.
double signed_distance_to_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace palpebra::dataset
