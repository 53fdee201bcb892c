// A body's catenary mooring lines (floatdock/mooring/mooring_line_set.hpp).
#include "floatdock/mooring/mooring_line_set.hpp"

#include <cmath>
#include <set>
#include <utility>

#include "floatdock/core/rotation.hpp"
#include "floatdock/core/errors.hpp"

namespace floatdock::mooring {
namespace {

using core::skew;

void require_finite_point(const std::string& field, const Eigen::Vector3d& p) {
  if (!p.allFinite()) throw InputError(field + ": expected finite coordinates (m)");
}

}  // namespace

MooringLineSet build_mooring_line_set(std::vector<MooringLine> lines,
                                      const CatenaryOptions& options) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const MooringLine& l = lines[i];
    const std::string what = "mooring line " + std::to_string(i) + " '" + l.name + "'";
    if (l.name.empty()) throw InputError(what + ": name: empty; expected a line name");
    if (!names.insert(l.name).second) {
      throw InputError(what + ": name: used twice; expected unique line names");
    }
    require_finite_point(what + ": p_WA_W (anchor)", l.p_WA_W);
    require_finite_point(what + ": p_BF_B (fairlead)", l.p_BF_B);
    check_catenary_line(l.line, what.c_str());
  }
  require_positive("mooring options: tolerance", options.tolerance);
  require_positive("mooring options: max_strain", options.max_strain);
  if (options.max_iterations < 1) {
    throw InputError("mooring options: max_iterations: " +
                     std::to_string(options.max_iterations) + " must be >= 1");
  }
  MooringLineSet model;
  model.lines = std::move(lines);
  model.options = options;
  return model;
}

MooringLineSetWorkspace::MooringLineSetWorkspace(const MooringLineSet& model)
    : solutions(model.lines.size()),
      p_WF_W(model.lines.size(), Eigen::Vector3d::Zero()),
      f_F_W(model.lines.size(), Eigen::Vector3d::Zero()),
      span_x(model.lines.size(), 0.0),
      span_z(model.lines.size(), 0.0) {}

MooringLoad evaluate_mooring_line_set(const MooringLineSet& model,
                                      MooringLineSetWorkspace& ws, const core::Pose& X_WB,
                                      bool warm_start) {
  MooringLoad load;
  const Eigen::Matrix3d R_WB = X_WB.rotation();
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
  P(2, 2) = 0.0;
  for (std::size_t i = 0; i < model.lines.size(); ++i) {
    const MooringLine& l = model.lines[i];
    const Eigen::Vector3d rho = R_WB * l.p_BF_B;  // from the body origin to the fairlead, in W
    const Eigen::Vector3d p_WF_W = X_WB.p_AB_A + rho;
    ws.p_WF_W[i] = p_WF_W;
    Eigen::Vector3d to_anchor = l.p_WA_W - p_WF_W;
    to_anchor.z() = 0.0;
    const double x = to_anchor.norm();
    const double z = p_WF_W.z() - l.p_WA_W.z();
    ws.span_x[i] = x;
    ws.span_z[i] = z;
    const CatenarySolution previous = ws.solutions[i];
    ws.solutions[i] = solve_catenary(l.line, x, z, model.options,
                                     warm_start ? &previous : nullptr);
    const CatenarySolution& s = ws.solutions[i];
    if (!s.converged()) {
      ++load.lines_not_converged;
      ws.f_F_W[i].setZero();
      continue;
    }
    const bool vertical = x <= 1e-12 * l.line.length;
    const Eigen::Vector3d u = vertical ? Eigen::Vector3d::UnitX() : Eigen::Vector3d(to_anchor / x);
    const Eigen::Vector3d f = s.fairlead_h * u - s.fairlead_v * e_z;
    ws.f_F_W[i] = f;
    load.F_Bo_W.force += f;
    load.F_Bo_W.torque += rho.cross(f);

    const Eigen::Matrix2d& K = s.stiffness;
    const double h_over_x = vertical ? K(0, 0) : s.fairlead_h / x;
    const Eigen::Matrix3d uu = u * u.transpose();
    const Eigen::Matrix3d G = -K(0, 0) * uu - h_over_x * (P - uu) + K(0, 1) * u * e_z.transpose() +
                              K(1, 0) * e_z * u.transpose() - K(1, 1) * e_z * e_z.transpose();
    const Eigen::Matrix3d S = skew(rho);
    load.stiffness.block<3, 3>(0, 0) -= G;
    load.stiffness.block<3, 3>(0, 3) += G * S;
    load.stiffness.block<3, 3>(3, 0) -= S * G;
    load.stiffness.block<3, 3>(3, 3) += S * G * S - skew(f) * S;
  }
  return load;
}

}  // namespace floatdock::mooring
