#pragma once

#include <string>
#include <vector>

#include "rayset/core/ray.h"
#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {

// Closed space curves, sampled at `count` points over one period (the last point is not
// repeated), as centrelines of knotted tubes: test objects with thin parts, holes and many
// silhouette edges, unlike the meshes of scans.

// The (p, q) torus knot on the torus of radii 2 and 1 about the z axis: (r cos pφ, r sin pφ,
// −sin qφ) with r = 2 + cos qφ; (2, 3) is the trefoil. p, q >= 1 coprime.
std::vector<Vec3> TorusKnotCurve(int p, int q, int count);
// The figure-eight knot ((2 + cos 2t) cos 3t, (2 + cos 2t) sin 3t, sin 4t): not a torus knot.
std::vector<Vec3> FigureEightKnotCurve(int count);

// A closed tube of radius `radius_m` about the closed polyline `centreline`: a ring of `sides`
// vertices around every point, in frames carried along the curve by parallel transport (the
// twist left when the frame comes back spread evenly over the rings), quads split into triangles
// wound outward, smooth vertex normals. Throws InputError for fewer than 3 points or sides, a
// non-positive radius, or two consecutive equal points.
TriangleMesh MakeTube(const std::vector<Vec3>& centreline, double radius_m, int sides);

// The knotted tubes by name, each a tube of 16 sides round 480 points of its curve, with a
// radius that keeps it clear of itself (at most a third of the closest approach of two stretches
// of the curve, and below its least radius of curvature): "trefoil" (the (2, 3) torus knot,
// radius 0.4), "cinquefoil" ((2, 5), 0.3), "torus-3-4" (0.35), "torus-3-5" (0.3) and
// "figure-eight" (0.3), in the curves' units (about 6 across). Throws InputError for another name.
TriangleMesh MakeKnotTube(const std::string& name);
// The names MakeKnotTube knows.
std::vector<std::string> KnotTubeNames();

}  // namespace rayset::scene
