#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include "rayset/core/lattice.h"
#include "rayset/core/ray.h"

namespace rayset::raysets {

// The reverse mappings accept a ray as one of the rayset's own when its direction (or the
// direction from its line to a point it must pass through) is within this angle of the wanted
// one; rounding in Support → Reverse stays far below it.
inline constexpr double kReverseAngleTolerance_rad = 1e-6;

// A parametric plane F(a, b) = origin + a · a_axis + b · b_axis: the camera plane F of Eqs. 3-6
// and 3-7 and the UV and ST planes F and G of Eq. 3-10. The axes need not be unit or orthogonal
// (a light slab's planes are often sheared), only independent.
struct ParametricPlane {
  Vec3 origin = Vec3::Zero();
  Vec3 a_axis = Vec3::UnitX();
  Vec3 b_axis = Vec3::UnitY();

  Vec3 At(double a, double b) const { return origin + a * a_axis + b * b_axis; }
  // The unit normal a_axis × b_axis.
  Vec3 normal() const { return a_axis.cross(b_axis).normalized(); }

  // Where the line point + λ · direction meets the plane: the plane's parameters (a, b) and λ.
  struct Hit {
    double a = 0;
    double b = 0;
    double lambda = 0;
  };
  // nullopt when the line is parallel to the plane.
  std::optional<Hit> Intersect(const Vec3& point, const Vec3& direction) const;

  // Throws InputError naming `what` when a vector is not finite or the axes are dependent.
  void Check(const std::string& what) const;
  nlohmann::json ToJson() const;
  // Reads {"origin": [x,y,z], "a_axis": [...], "b_axis": [...]} and checks it.
  static ParametricPlane FromJson(const nlohmann::json& json, const std::string& what);
};

// Throws InputError unless a periodic axis spans one full turn (count · step = ±2π); periodic
// axes of a lattice are angles.
void CheckAngleAxis(const LatticeAxis& axis, const std::string& what);

// The representative of `angle_rad` (mod 2π) in the turn centred on the axis's samples,
// [mid − π, mid + π). For a periodic axis that turn is [first − step/2, first − step/2 + 2π),
// so every lattice sample maps to itself.
double WrapAngleToAxis(double angle_rad, const LatticeAxis& axis);

}  // namespace rayset::raysets
