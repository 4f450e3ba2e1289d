// palpebra/auto_rig/iris_aperture.hpp: where a scan's whole-globe iris points, and its pupil.
//
// For an iris that is a whole inner globe (the iris-kind triangles wrap around
// the eye's centre: the mean unit direction to their vertices is shorter than
// 0.5), whose centroid says nothing of where it points. A disc or cone iris
// (built-in head) is not measured: found is false, and its centroid is its axis.
// The iris's front: the eyeball's iris-kind triangles (PartKind::iris) that lie
// within 1 mm of the outermost iris vertex (distance from eye.centre) and face
// outward. It is an annulus about the iris's axis (a disc, a cone, or the front
// of a scan's whole inner iris globe), so its area-weighted mean direction from
// the centre is near that axis. Its inner edge is the pupil: per 24 sectors
// around the axis the innermost front vertex; the pupil radius is their median.
// Where there is such an aperture, the axis is then moved to its centre (the
// mean of the innermost vertices within 1.5 pupil radii: the rim), three times. A front reaching within
// 0.3 mm of the axis has no aperture (the pupil is painted or a separate part). Works on the mesh as given, posed or at rest: nothing depends
// on the eye's rotation. ICT-FaceKit: the whole-globe iris's front is an
// annulus from a 1.36 mm pupil hole out to 7.5 mm, about an axis 2° from the
// iris globe's centroid.
#pragma once

#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

struct IrisAperture {
  bool found = false;        // the eye's iris is a whole inner globe with an outward-facing front
  Vec3 axis = Vec3::UnitZ();  // unit, from eye.centre through the iris's centre
  float pupil_radius_mm = 0;  // the front's inner edge about the axis; 0 without an aperture
  float pupil_depth_mm = 0;   // that edge's mean distance from the centre along the axis
  float front_radius_mm = 0;  // its outer edge
};

// Measures eye's iris among mesh triangles whose three vertices are eye.vertices.
IrisAperture measure_iris_aperture(const Mesh& mesh, const Eyeball& eye);

}  // namespace palpebra
