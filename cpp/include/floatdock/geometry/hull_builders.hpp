#pragma once
/// @file hull_builders.hpp
/// Parametric hulls in the body frame (x forward from the aft end, y to port, z up from keel).

#include "floatdock/geometry/hull.hpp"

namespace floatdock::geometry {

/// A rectangular box x ∈ [0, L], y ∈ [−B/2, B/2], z ∈ [0, D] (m); 8 vertices, 12 triangles.
/// InputError unless all three dimensions are finite and positive.
Hull box_hull(double length, double breadth, double depth);

}  // namespace floatdock::geometry
