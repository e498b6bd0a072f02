#pragma once

#include <random>

#include "rayset/core/rayset.h"
#include "rayset/raysets/occm_cylinder.h"

namespace rayset::raysets::testing {

// A uniformly random point of the lattice's extent (each axis from half a step before its first
// sample to half a step after its last).
Params RandomParams(const Lattice& lattice, std::mt19937* rng);

// Expects Reverse(Support(u)) = u within `tolerance`, per axis (mod 2π on periodic axes), at
// every lattice sample and at `random_count` random points of the lattice's extent.
void ExpectReverseInvertsSupport(const Rayset& rayset, double tolerance, int random_count = 200);

// Expects the two rays to have the same origin and direction within `tolerance`.
void ExpectSameRay(const Ray& expected, const Ray& actual, double tolerance);

// The distance from `point` to the line of `ray`.
double DistanceToLine(const Ray& ray, const Vec3& point);

// A cylinder of radius 0.8 m and height 1.5 m, turned and moved off the origin: no axis of its
// frame is a world axis.
OccmCylinder TiltedOccmCylinder();

}  // namespace rayset::raysets::testing
