#include "floatdock/hydrostatics/equilibrium.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "floatdock/core/errors.hpp"
#include "floatdock/hydrostatics/monotone_root.hpp"

namespace floatdock::hydrostatics {
namespace {

constexpr int kUnknowns = 3;  // z_origin, heel, trim

// Force and moment balance at a pose, r = (V − V_t, Qx − V_t x_G, Qy − V_t y_G) in E, and its
// derivative with respect to (z_origin, heel, trim).
struct Balance {
  Eigen::Vector3d r;
  Eigen::Matrix3d J;
};

class BalanceProblem {
 public:
  BalanceProblem(const geometry::HullSections& sections, const MassProperties& load,
                 const EquilibriumOptions& options, const BallastLoad& ballast)
      : sections_(sections),
        load_(load),
        options_(options),
        ballast_(ballast),
        workspace_(sections),
        tank_workspace_(has_tanks() ? *ballast.tanks : TankSet()) {
    double water_mass = 0.0;
    if (has_tanks()) {
      for (std::size_t i = 0; i < ballast.tanks->size(); ++i) {
        water_mass += (*ballast.tanks)[i].density() * ballast.volumes[static_cast<Eigen::Index>(i)];
      }
    }
    target_volume_ = (load.mass + water_mass) / options.rho;
    solid_volume_ = load.mass / options.rho;
  }

  bool has_tanks() const { return ballast_.tanks != nullptr && ballast_.tanks->size() > 0; }
  double target_volume() const { return target_volume_; }
  HullWorkspace& workspace() { return workspace_; }
  const TankSetWorkspace& tank_workspace() const { return tank_workspace_; }

  Balance evaluate(const FloatingPose& pose) {
    evaluate_hull(sections_, pose, Eigen::VectorXd(), workspace_);
    const ClippedIntegrals& s = workspace_.total;
    const Eigen::Matrix3d R = rotation_of(pose);
    const Eigen::Vector3d g = R * load_.cog;  // G relative to the body origin, E axes
    const double Vs = solid_volume_;
    Balance b;
    b.r << s.volume - target_volume_, s.first_moment.x() - Vs * g.x(),
        s.first_moment.y() - Vs * g.y();
    // d/d(δt, ω): the clipped region, minus the masses moving with the body.
    Eigen::Matrix<double, 3, 6> D = clipped_region_derivative(s, -pose.z_origin, false);
    D(1, 0) -= Vs;
    D(1, 4) -= Vs * g.z();
    D(1, 5) += Vs * g.y();
    D(2, 1) -= Vs;
    D(2, 3) += Vs * g.z();
    D(2, 5) -= Vs * g.x();
    if (has_tanks()) {
      // Tank water, re-levelled at this pose: its weight at the clipped centroid, and its
      // derivative at fixed volume (the free-surface effect).
      evaluate_tanks(*ballast_.tanks, pose, ballast_.volumes, tank_workspace_);
      for (std::size_t i = 0; i < ballast_.tanks->size(); ++i) {
        const TankState& t = tank_workspace_.states[i];
        const double ratio = (*ballast_.tanks)[i].density() / options_.rho;
        b.r(1) -= ratio * t.water.first_moment.x();
        b.r(2) -= ratio * t.water.first_moment.y();
        if (t.volume > 0.0) {
          const auto Dw = clipped_region_derivative(t.water, t.level - pose.z_origin, true);
          D.row(1) -= ratio * Dw.row(1);
          D.row(2) -= ratio * Dw.row(2);
        }
      }
    }
    // (δt, ω) per unit change of z_origin, heel, trim: d/dheel of R_y(θ)R_x(φ) is a rotation
    // about R_y(θ) e_x, d/dtrim about e_y, both about the body origin.
    Eigen::Matrix<double, 6, 3> T = Eigen::Matrix<double, 6, 3>::Zero();
    T(2, 0) = 1.0;
    T(3, 1) = std::cos(pose.trim);
    T(5, 1) = -std::sin(pose.trim);
    T(4, 2) = 1.0;
    b.J = D * T;
    return b;
  }

  // The centre of gravity of load and water at the last evaluated pose, E (from the body
  // origin) and the total mass.
  Eigen::Vector3d total_cog_E(const FloatingPose& pose, double& total_mass) const {
    Eigen::Vector3d moment = load_.mass * (rotation_of(pose) * load_.cog);
    total_mass = load_.mass;
    if (has_tanks()) {
      for (std::size_t i = 0; i < ballast_.tanks->size(); ++i) {
        const TankState& t = tank_workspace_.states[i];
        Eigen::Vector3d c = t.centroid_E - Eigen::Vector3d(0.0, 0.0, pose.z_origin);
        moment += t.mass * c;
        total_mass += t.mass;
      }
    }
    return moment / total_mass;
  }

  // Residual scaled to be dimensionless: volume by V_t, moments by V_t L.
  Eigen::Vector3d scale() const {
    const double L = sections_.length;
    return Eigen::Vector3d(1.0 / target_volume_, 1.0 / (target_volume_ * L),
                           1.0 / (target_volume_ * L));
  }

  const geometry::HullSections& sections() const { return sections_; }
  const EquilibriumOptions& options() const { return options_; }

 private:
  const geometry::HullSections& sections_;
  MassProperties load_;
  EquilibriumOptions options_;
  BallastLoad ballast_;
  HullWorkspace workspace_;
  TankSetWorkspace tank_workspace_;
  double target_volume_ = 0.0;
  double solid_volume_ = 0.0;
};

struct NewtonOutcome {
  FloatingPose pose;
  int iterations = 0;
  EquilibriumStatus status = EquilibriumStatus::kMaxIterations;
};

FloatingPose with_unknowns(const Eigen::Vector3d& u) { return FloatingPose{u(0), u(1), u(2)}; }
Eigen::Vector3d unknowns_of(const FloatingPose& p) {
  return Eigen::Vector3d(p.z_origin, p.heel, p.trim);
}

// Newton with backtracking on the active unknowns (mask) and residual rows (the same mask:
// z ↔ force, heel ↔ roll moment (row 2), trim ↔ pitch moment (row 1)).
NewtonOutcome newton(BalanceProblem& problem, FloatingPose start, const bool active[3]) {
  // Residual row that each unknown balances.
  const int row_of[kUnknowns] = {0, 2, 1};
  int n = 0, unknown[3], row[3];
  for (int k = 0; k < kUnknowns; ++k) {
    if (active[k]) {
      unknown[n] = k;
      row[n] = row_of[k];
      ++n;
    }
  }
  const Eigen::Vector3d scale = problem.scale();
  const double tol_v = problem.options().volume_tolerance;
  const double tol_m = problem.options().lever_tolerance;
  auto merit_of = [&](const Balance& b) {
    double m = 0.0;
    for (int i = 0; i < n; ++i) m += std::pow(b.r(row[i]) * scale(row[i]), 2);
    return m;
  };
  auto converged = [&](const Balance& b) {
    for (int i = 0; i < n; ++i) {
      const double tol = row[i] == 0 ? tol_v : tol_m;
      if (!(std::abs(b.r(row[i]) * scale(row[i])) <= tol)) return false;
    }
    return true;
  };
  NewtonOutcome out;
  out.pose = start;
  Balance b = problem.evaluate(out.pose);
  double merit = merit_of(b);
  for (out.iterations = 0; out.iterations < problem.options().max_iterations; ++out.iterations) {
    if (converged(b)) {
      out.status = EquilibriumStatus::kConverged;
      return out;
    }
    Eigen::MatrixXd J(n, n);
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) {
      r(i) = b.r(row[i]) * scale(row[i]);
      for (int j = 0; j < n; ++j) J(i, j) = b.J(row[i], unknown[j]) * scale(row[i]);
    }
    Eigen::VectorXd step = J.colPivHouseholderQr().solve(-r);
    if (!step.allFinite()) step = -r;  // singular Jacobian: fall back to a small descent step
    // Keep angle steps moderate: the linear model is poor beyond ~0.2 rad.
    for (int i = 0; i < n; ++i) {
      if (unknown[i] > 0 && std::abs(step(i)) > 0.2) step *= 0.2 / std::abs(step(i));
    }
    bool accepted = false;
    double lambda = 1.0;
    for (int trial = 0; trial < 40; ++trial, lambda *= 0.5) {
      Eigen::Vector3d u = unknowns_of(out.pose);
      for (int i = 0; i < n; ++i) u(unknown[i]) += lambda * step(i);
      const FloatingPose candidate = with_unknowns(u);
      const Balance cb = problem.evaluate(candidate);
      const double cm = merit_of(cb);
      if (cm < (1.0 - 1e-4 * lambda) * merit || converged(cb)) {
        out.pose = candidate;
        b = cb;
        merit = cm;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      out.status = converged(b) ? EquilibriumStatus::kConverged : EquilibriumStatus::kNoDescent;
      return out;
    }
  }
  out.status = converged(b) ? EquilibriumStatus::kConverged : EquilibriumStatus::kMaxIterations;
  return out;
}

// The z_origin at which the hull, at the heel and trim of `pose`, displaces the target volume
// (safeguarded Newton on a bracket from "deck awash" to "keel dry"); false if even the whole
// hull cannot. The bracket makes every start robust, whatever the previous state was.
bool origin_height_for_volume(BalanceProblem& problem, FloatingPose& pose) {
  const auto& sections = problem.sections();
  const Eigen::Matrix3d R = rotation_of(pose);
  double z_min = INFINITY, z_max = -INFINITY;  // E heights of the hull relative to its origin
  for (const auto& slab : sections.slabs) {
    const Eigen::VectorXd z = slab.vertices * R.row(2).transpose();
    z_min = std::min(z_min, z.minCoeff());
    z_max = std::max(z_max, z.maxCoeff());
  }
  const double V_t = problem.target_volume();
  pose.z_origin = -z_max;
  problem.evaluate(pose);
  if (problem.workspace().total.volume < V_t * (1.0 - 1e-12)) return false;
  auto f = [&](double z, double& value, double& slope) {
    pose.z_origin = z;
    problem.evaluate(pose);
    value = V_t - problem.workspace().total.volume;
    slope = problem.workspace().total.area;
  };
  const auto root = solve_monotone_root(f, -z_max, -z_min, 1e-13 * (z_max - z_min + 1.0),
                                        1e-13 * V_t);
  pose.z_origin = root.x;
  return true;
}

// GM_T, GM_L of a free-floating body from the total stiffness with heave eliminated, for a
// total mass with its centre of gravity g_E (from the body origin, E axes) frozen in the body.
void metacentric_heights(const HydrostaticProperties& h, double mass, const Eigen::Vector3d& g_E,
                         double g, double& gm_t, double& gm_l) {
  Eigen::Matrix<double, 6, 6> C = h.stiffness;
  const double W = mass * g;
  C(3, 3) -= W * g_E.z();
  C(3, 5) += W * g_E.x();
  C(4, 4) -= W * g_E.z();
  C(4, 5) += W * g_E.y();
  if (!(C(2, 2) > 0.0) || !(W > 0.0)) return;
  gm_t = (C(3, 3) - C(3, 2) * C(2, 3) / C(2, 2)) / W;
  gm_l = (C(4, 4) - C(4, 2) * C(2, 4) / C(2, 2)) / W;
}

void validate(const MassProperties& load, const EquilibriumOptions& options,
              const BallastLoad& ballast) {
  require_positive("mass (kg)", load.mass);
  if (!load.cog.allFinite()) throw InputError("cog: expected three finite coordinates (m)");
  require_positive("rho (kg/m³)", options.rho);
  require_positive("g (m/s²)", options.g);
  const std::size_t n = ballast.tanks ? ballast.tanks->size() : 0;
  if (static_cast<std::size_t>(ballast.volumes.size()) != n) {
    throw InputError("tank volumes: " + std::to_string(ballast.volumes.size()) +
                     " values for " + std::to_string(n) + " tanks");
  }
  // Each volume within [0, capacity] (evaluate_tank's check, naming the tank), before solving.
  if (n > 0) {
    TankSetWorkspace workspace(*ballast.tanks);
    evaluate_tanks(*ballast.tanks, FloatingPose{}, ballast.volumes, workspace);
  }
}

}  // namespace

BalanceResidual equilibrium_balance(const geometry::HullSections& sections,
                                    const MassProperties& load, const FloatingPose& pose,
                                    const EquilibriumOptions& options,
                                    const BallastLoad& ballast) {
  validate(load, options, ballast);
  BalanceProblem problem(sections, load, options, ballast);
  const Balance b = problem.evaluate(pose);
  return BalanceResidual{b.r, b.J};
}

const char* to_string(EquilibriumStatus status) {
  switch (status) {
    case EquilibriumStatus::kConverged: return "converged";
    case EquilibriumStatus::kSinks: return "sinks";
    case EquilibriumStatus::kMaxIterations: return "max_iterations";
    case EquilibriumStatus::kNoDescent: return "no_descent";
  }
  return "unknown";
}

EquilibriumResult solve_equilibrium(const geometry::HullSections& sections,
                                    const MassProperties& load, const EquilibriumOptions& options,
                                    const BallastLoad& ballast) {
  validate(load, options, ballast);
  BalanceProblem problem(sections, load, options, ballast);
  EquilibriumResult result;
  FloatingPose start;
  if (!origin_height_for_volume(problem, start)) {
    result.status = EquilibriumStatus::kSinks;
    result.message = "the fully submerged hull displaces less than the mass of " +
                     format_number(problem.target_volume() * options.rho) + " kg";
    return result;
  }
  const bool all[3] = {true, true, true};
  const NewtonOutcome out = newton(problem, start, all);
  result.status = out.status;
  result.pose = out.pose;
  result.iterations = out.iterations;
  problem.evaluate(out.pose);
  result.hydrostatics =
      hydrostatic_properties(sections, out.pose, problem.workspace(), options.rho, options.g);
  double total_mass = 0.0;
  const Eigen::Vector3d g_E = problem.total_cog_E(out.pose, total_mass);
  result.total.mass = total_mass;
  result.total.cog = rotation_of(out.pose).transpose() * g_E;
  metacentric_heights(result.hydrostatics, total_mass, g_E, options.g, result.gm_t_solid,
                      result.gm_l_solid);
  result.tanks = problem.tank_workspace().states;
  if (!result.tanks.empty() && result.hydrostatics.volume > 0.0) {
    result.free_surface =
        free_surface_correction(result.tanks, options.rho, result.hydrostatics.volume);
  }
  result.gm_t = result.gm_t_solid - result.free_surface.transverse;
  result.gm_l = result.gm_l_solid - result.free_surface.longitudinal;
  result.message = std::string(to_string(out.status)) + " after " +
                   std::to_string(out.iterations) + " Newton iterations";
  return result;
}

std::vector<GzPoint> gz_curve(const geometry::HullSections& sections, const MassProperties& load,
                              const std::vector<double>& heels, bool free_trim,
                              const EquilibriumOptions& options, const BallastLoad& ballast) {
  validate(load, options, ballast);
  for (double heel : heels) require_finite("heel", heel);
  const EquilibriumResult upright = solve_equilibrium(sections, load, options, ballast);
  std::vector<GzPoint> curve;
  curve.reserve(heels.size());
  if (upright.status == EquilibriumStatus::kSinks) {
    for (double heel : heels) curve.push_back(GzPoint{heel, NAN, NAN, NAN, NAN, false});
    return curve;
  }
  BalanceProblem problem(sections, load, options, ballast);
  // Continuation: each heel starts from the previous solution.
  FloatingPose pose = upright.pose;
  pose.heel = 0.0;
  if (!free_trim) pose.trim = upright.pose.trim;
  const bool active[3] = {true, false, free_trim};
  for (double heel : heels) {
    pose.heel = heel;
    // Continuation in trim only: the height comes from the volume at this heel, so a jump
    // from a steep heel back to a small one cannot start with the hull dry or sunk.
    if (!origin_height_for_volume(problem, pose)) {
      curve.push_back(GzPoint{heel, NAN, NAN, NAN, NAN, false});
      continue;
    }
    const NewtonOutcome out = newton(problem, pose, active);
    problem.evaluate(out.pose);  // tank water re-levelled at this heel
    const ClippedIntegrals& s = problem.workspace().total;
    double total_mass = 0.0;
    const Eigen::Vector3d g_E = problem.total_cog_E(out.pose, total_mass);
    GzPoint p;
    p.heel = heel;
    p.converged = out.status == EquilibriumStatus::kConverged;
    const double y_b = s.volume > 0.0 ? s.first_moment.y() / s.volume : 0.0;
    p.gz = g_E.y() - y_b;
    p.kn = -y_b;  // the keel point (body y = z = 0) has E y = 0 for R_y R_x
    p.draft = draft_at(out.pose, sections.x_min + 0.5 * sections.length);
    p.trim = out.pose.trim;
    curve.push_back(p);
    if (p.converged) pose = out.pose;
  }
  return curve;
}

}  // namespace floatdock::hydrostatics
