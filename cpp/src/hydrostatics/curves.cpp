#include "floatdock/hydrostatics/curves.hpp"

#include <cmath>

#include "floatdock/core/errors.hpp"

namespace floatdock::hydrostatics {

std::vector<HydrostaticProperties> curves_of_form(const geometry::HullSections& sections,
                                                  const std::vector<double>& drafts, double rho,
                                                  double g) {
  HullWorkspace workspace(sections);
  std::vector<HydrostaticProperties> table;
  table.reserve(drafts.size());
  const double x_mid = sections.x_min + 0.5 * sections.length;
  for (double draft : drafts) {
    require_finite("draft (m)", draft);
    const FloatingPose pose = pose_from_draft(x_mid, draft, 0.0, 0.0);
    evaluate_hull(sections, pose, Eigen::VectorXd(), workspace);
    table.push_back(hydrostatic_properties(sections, pose, workspace, rho, g));
  }
  return table;
}

Eigen::MatrixXd cross_curves(const geometry::HullSections& sections,
                             const std::vector<double>& displacements,
                             const std::vector<double>& heels, double lcg,
                             const EquilibriumOptions& options) {
  Eigen::MatrixXd kn(static_cast<Eigen::Index>(displacements.size()),
                     static_cast<Eigen::Index>(heels.size()));
  for (std::size_t i = 0; i < displacements.size(); ++i) {
    require_positive("displacement (kg)", displacements[i]);
    const auto curve = gz_curve(sections, MassProperties{displacements[i], {lcg, 0.0, 0.0}},
                                heels, true, options);
    for (std::size_t j = 0; j < heels.size(); ++j) {
      kn(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          curve[j].converged ? curve[j].kn : NAN;
    }
  }
  return kn;
}

}  // namespace floatdock::hydrostatics
