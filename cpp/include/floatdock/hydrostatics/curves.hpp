#pragma once
/// @file curves.hpp
/// Tables a naval architect expects: curves of form (upright hydrostatics against draught) and
/// cross curves of stability (KN against heel for a range of displacements).

#include <vector>

#include "floatdock/geometry/hull_sections.hpp"
#include "floatdock/hydrostatics/equilibrium.hpp"
#include "floatdock/hydrostatics/hull_hydrostatics.hpp"

namespace floatdock::hydrostatics {

/// Upright (zero heel and trim) hydrostatics at each mid-ship draught (m).
std::vector<HydrostaticProperties> curves_of_form(const geometry::HullSections& sections,
                                                  const std::vector<double>& drafts, double rho,
                                                  double g);

/// KN (m) at each (displacement, heel): row i for displacements[i] (kg), column j for heels[j]
/// (rad), with free trim and the centre of gravity on the keel at `lcg` (body x, m), so KN is
/// independent of KG. NaN where the hull cannot carry the displacement or the balance fails.
Eigen::MatrixXd cross_curves(const geometry::HullSections& sections,
                             const std::vector<double>& displacements,
                             const std::vector<double>& heels, double lcg,
                             const EquilibriumOptions& options);

}  // namespace floatdock::hydrostatics
