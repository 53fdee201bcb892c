#include "floatdock/simulation/girder_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "floatdock/core/errors.hpp"

namespace floatdock::simulation {

using Eigen::Index;

const char* to_string(GirderCoupling coupling) {
  switch (coupling) {
    case GirderCoupling::kNone: return "none";
    case GirderCoupling::kOneWay: return "one_way";
    case GirderCoupling::kTwoWay: return "two_way";
  }
  return "none";
}

GirderCoupling girder_coupling_from_string(const std::string& field, const std::string& text) {
  if (text == "none") return GirderCoupling::kNone;
  if (text == "one_way") return GirderCoupling::kOneWay;
  if (text == "two_way") return GirderCoupling::kTwoWay;
  throw InputError(field + ": '" + text + "'; expected 'none', 'one_way' or 'two_way'");
}

namespace {

Eigen::VectorXd as_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Index>(v.size()));
}

// Element e with x_e ≤ x < x_{e+1} (the last element for x = x_n).
Index element_at(const Eigen::VectorXd& x, double p) {
  const auto it = std::upper_bound(x.data(), x.data() + x.size(), p);
  const Index e = static_cast<Index>(it - x.data()) - 1;
  return std::clamp<Index>(e, 0, x.size() - 2);
}

// The body-z acceleration of the dock point (x, 0, 0) (m/s²; ν, ν̇ in body axes).
double point_acceleration_z(const dynamics::Vector6d& nu, const dynamics::Vector6d& nu_dot,
                            double x) {
  const Eigen::Vector3d v = nu.head<3>(), w = nu.tail<3>();
  const Eigen::Vector3d r(x, 0.0, 0.0);
  const Eigen::Vector3d a =
      nu_dot.head<3>() + w.cross(v) + nu_dot.tail<3>().cross(r) + w.cross(w.cross(r));
  return a.z();
}

}  // namespace

GirderSolver::GirderSolver(const GirderModel& model, const std::vector<double>& stations,
                           const hydrostatics::TankSet& tanks,
                           const contact::DockingBlocks& blocks, Eigen::Index rail_masses,
                           GirderSide side)
    : model_(&model),
      tanks_(&tanks),
      solver_(structure::BeamModel(as_vector(stations), model.sections, Eigen::VectorXd(),
                                   structure::BeamSupport::kChord, model.theory)),
      workspace_(solver_.model()),
      side_(side) {
  const structure::BeamModel& beam = solver_.model();
  const Eigen::VectorXd& x = beam.stations();
  const Index nodes = beam.node_count(), elements = beam.element_count();
  if (model.lightship_mass_per_length.size() != elements) {
    throw InputError("girder.lightship_mass_per_length: " +
                     std::to_string(model.lightship_mass_per_length.size()) +
                     " entries; expected one per slab (" + std::to_string(elements) + ")");
  }
  if (!model.lightship_mass_per_length.allFinite() ||
      (elements > 0 && model.lightship_mass_per_length.minCoeff() < 0.0)) {
    throw InputError("girder.lightship_mass_per_length: expected finite values >= 0 (kg/m)");
  }
  if (model.point_mass_x.size() != model.point_mass.size()) {
    throw InputError("girder.point_mass_x, point_mass: " +
                     std::to_string(model.point_mass_x.size()) + " and " +
                     std::to_string(model.point_mass.size()) + " entries; expected as many");
  }
  for (Index i = 0; i < model.point_mass_x.size(); ++i) {
    const double p = model.point_mass_x(i);
    if (!std::isfinite(p) || p < x(0) || p > x(nodes - 1) || !std::isfinite(model.point_mass(i)) ||
        model.point_mass(i) < 0.0) {
      throw InputError("girder.point_mass[" + std::to_string(i) + "]: x = " + std::to_string(p) +
                       " m, mass = " + std::to_string(model.point_mass(i)) +
                       " kg; expected x within the stations and a mass >= 0");
    }
  }
  if (!(model.tolerance > 0.0) || model.max_iterations < 1) {
    throw InputError("girder.tolerance, max_iterations: expected > 0 m and >= 1");
  }
  const Index tank_count = static_cast<Index>(tanks.size());
  tank_x0_.resize(tank_count);
  tank_x1_.resize(tank_count);
  for (Index t = 0; t < tank_count; ++t) {
    const auto& b = tanks[static_cast<std::size_t>(t)].bounds();
    tank_x0_(t) = std::max(b(0, 0), x(0));
    tank_x1_(t) = std::min(b(1, 0), x(nodes - 1));
  }
  const Index block_count = static_cast<Index>(blocks.size());
  block_station_.setConstant(block_count, -1);
  for (Index i = 0; i < block_count && side == GirderSide::kDock; ++i) {
    const double bx = blocks.blocks[static_cast<std::size_t>(i)].p_DB_D.x();
    const Index e = element_at(x, bx);
    const Index j = std::abs(x(e) - bx) <= std::abs(x(e + 1) - bx) ? e : e + 1;
    if (std::abs(x(j) - bx) <= 1e-6 * std::max(1.0, std::abs(bx))) {
      block_station_(i) = static_cast<int>(j);
    } else if (model.coupling == GirderCoupling::kTwoWay) {
      throw InputError("girder: block '" + blocks.blocks[static_cast<std::size_t>(i)].name +
                       "' at x = " + std::to_string(bx) +
                       " m is not at a slab station; expected every block on a station for "
                       "two-way coupling (the slab stations include the block rows)");
    }
  }
  slab_points_ = 0;  // the slabs' buoyancy is distributed (uniform and linear parts)
  rail_masses_ = rail_masses;
  mass_points_ = model.point_mass.size() + rail_masses;
  point_x_.setConstant(mass_points_, x(0));
  point_m_.setZero(mass_points_);
  point_x_.head(model.point_mass.size()) = model.point_mass_x;
  point_m_.head(model.point_mass.size()) = model.point_mass;
  block_points_ = block_count;
  const Index points = slab_points_ + mass_points_ + block_points_ + nodes;
  loads_.distributed.setZero(elements);
  loads_.distributed_slope.setZero(elements);
  loads_.point_positions.setZero(points);
  loads_.point_forces.setZero(points);
  for (Index i = 0; i < mass_points_; ++i) {
    loads_.point_positions(slab_points_ + i) = point_x_(i);
  }
  for (Index i = 0; i < block_points_; ++i) {
    loads_.point_positions(slab_points_ + mass_points_ + i) =
        std::clamp(blocks.blocks[static_cast<std::size_t>(i)].p_DB_D.x(), x(0), x(nodes - 1));
  }
  for (Index j = 0; j < nodes; ++j) {
    loads_.point_positions(slab_points_ + mass_points_ + block_points_ + j) = x(j);
  }
  element_mass_.setZero(elements);
  element_moment_.setZero(elements);
  deflection_.setZero(nodes);
  displacement_.setZero(2 * nodes);
  block_offsets_.setZero(block_count);
  springs_.setZero(nodes);
  factored_springs_.setZero(nodes);
  relaxed_.setZero(nodes);
}

void GirderSolver::set_deflection(const Eigen::Ref<const Eigen::VectorXd>& w) {
  if (w.size() != deflection_.size() || !w.allFinite()) {
    throw InputError("girder deflection: " + std::to_string(w.size()) +
                     " values; expected one finite value per station (" +
                     std::to_string(deflection_.size()) + ")");
  }
  deflection_ = w;
  for (Index j = 0; j < w.size(); ++j) displacement_(2 * j) = w(j);
  for (Index i = 0; i < block_offsets_.size(); ++i) {
    block_offsets_(i) = block_station_(i) >= 0 ? deflection_(block_station_(i)) : 0.0;
  }
}

void GirderSolver::assemble_loads(const GirderLoadState& s, bool relieve) {
  const structure::BeamModel& beam = solver_.model();
  const Eigen::VectorXd& x = beam.stations();
  const Index elements = beam.element_count();
  const double rzz = s.R_WB(2, 2);  // body z of the vertical
  auto gravity_and_inertia = [&](double px) {  // per unit mass, body z (m/s²)
    return -s.g * rzz - point_acceleration_z(s.nu, s.nu_dot, px);
  };
  // Per element: the mass (kg) of the lightship and the tank water and its first moment about
  // the element's middle (kg·m), so that each element's load has the exact resultant and
  // centroid (a uniform part and a linear part).
  for (Index e = 0; e < elements; ++e) {
    element_mass_(e) = model_->lightship_mass_per_length(e) * beam.element_length(e);
    element_moment_(e) = 0.0;
  }
  const Index tank_count = tank_x0_.size();
  for (Index t = 0; t < tank_count; ++t) {
    const hydrostatics::TankState& w = (*s.water)[static_cast<std::size_t>(t)];
    const double a = tank_x0_(t), b = tank_x1_(t), length = b - a;
    if (!(w.mass > 0.0) || !(length > 0.0)) continue;
    const double xc = std::clamp(w.centroid_body.x(), a, b);
    // Density λ(x) on [lo, hi] with the mass and centroid of the water: linear, or a
    // triangle from the end near the centroid when a linear one would turn negative.
    double lo = a, hi = b;
    if (xc < a + length / 3.0) {
      hi = a + 3.0 * (xc - a);
    } else if (xc > b - length / 3.0) {
      lo = b - 3.0 * (b - xc);
    }
    if (!(hi - lo > 1e-9 * std::max(1.0, length))) {  // all the water at one point: a thin strip
      lo = std::clamp(xc - 1e-3, a, b);
      hi = std::clamp(xc + 1e-3, a, b);
    }
    const double s_len = hi - lo, s_mid = 0.5 * (lo + hi);
    // λ(x) = c0 + c1 (x − s_mid): mass c0 s_len, first moment about s_mid c1 s_len³ / 12.
    const double c0 = w.mass / s_len;
    const double c1 = 12.0 * w.mass * (xc - s_mid) / (s_len * s_len * s_len);
    for (Index e = element_at(x, lo); e < elements && x(e) < hi; ++e) {
      const double o0 = std::max(lo, x(e)), o1 = std::min(hi, x(e + 1));
      if (o1 <= o0) continue;
      const double om = 0.5 * (o0 + o1), ol = o1 - o0;
      const double mass = (c0 + c1 * (om - s_mid)) * ol;      // exact for linear λ
      const double about_om = c1 * ol * ol * ol / 12.0;        // first moment about om
      element_mass_(e) += mass;
      element_moment_(e) += about_om + mass * (om - 0.5 * (x(e) + x(e + 1)));
    }
  }
  load_scale_ = 0.0;
  for (Index e = 0; e < elements; ++e) {
    const double length = beam.element_length(e), xm = 0.5 * (x(e) + x(e + 1));
    const double accel = gravity_and_inertia(xm);
    double force = element_mass_(e) * accel;
    load_scale_ += std::abs(force);
    double moment = element_moment_(e) * accel;  // about xm
    // The slab's buoyancy at its centre of buoyancy.
    const hydrostatics::ClippedIntegrals& slab = s.hull->slab[static_cast<std::size_t>(e)];
    if (slab.volume > 0.0) {
      const double buoyancy = s.rho * s.g * slab.volume * rzz;
      const double xb =
          std::clamp(hydrostatics::body_from_earth(s.pose, slab.centroid()).x(), x(e), x(e + 1));
      force += buoyancy;
      moment += buoyancy * (xb - xm);
      load_scale_ += std::abs(buoyancy);
    }
    loads_.distributed(e) = force / length;
    loads_.distributed_slope(e) = 12.0 * moment / (length * length * length);
  }
  if (s.rail_mass_x != nullptr && s.rail_mass != nullptr) {
    const Index fixed = mass_points_ - rail_masses_;
    for (Index i = 0; i < rail_masses_; ++i) {
      point_x_(fixed + i) = std::clamp((*s.rail_mass_x)(i), x(0), x(x.size() - 1));
      point_m_(fixed + i) = (*s.rail_mass)(i);
      loads_.point_positions(slab_points_ + fixed + i) = point_x_(fixed + i);
    }
  }
  for (Index i = 0; i < mass_points_; ++i) {
    loads_.point_forces(slab_points_ + i) = point_m_(i) * gravity_and_inertia(point_x_(i));
  }
  // Block reactions on the dock (body z, + up: the blocks press the dock down), or on the
  // vessel at the contact points (+ up: the blocks hold it).
  if (side_ == GirderSide::kVessel) {
    for (Index i = 0; i < block_points_; ++i) {
      const Index k = slab_points_ + mass_points_ + i;
      if (s.block_x != nullptr && s.block_force != nullptr) {
        loads_.point_positions(k) = std::clamp((*s.block_x)(i), x(0), x(x.size() - 1));
        loads_.point_forces(k) = (*s.block_force)(i);
      } else {
        loads_.point_forces(k) = 0.0;
      }
    }
  } else if (s.blocks != nullptr) {
    for (Index i = 0; i < block_points_; ++i) {
      loads_.point_forces(slab_points_ + mass_points_ + i) =
          s.blocks->f_DC_D[static_cast<std::size_t>(i)].z();
    }
  } else {
    loads_.point_forces.segment(slab_points_ + mass_points_, block_points_).setZero();
  }
  relieve_imbalance(relieve);
  // The springs' share S w of the modified Newton step (zero for one-way).
  const Index spring_base = slab_points_ + mass_points_ + block_points_;
  for (Index j = 0; j < deflection_.size(); ++j) {
    loads_.point_forces(spring_base + j) = solver_.node_springs()(j) * deflection_(j);
  }
}

// What the loads above leave unbalanced — the hydrodynamic added-mass and damping forces and
// the mooring, which act on the whole hull — is distributed like the dock's mass as the
// d'Alembert load of a rigid-body acceleration a(x) = a_G + α (x − x_G), so that the girder is
// in exact equilibrium (the chord reactions vanish). `load_imbalance_` keeps its size.
void GirderSolver::relieve_imbalance(bool apply) {
  const structure::BeamModel& beam = solver_.model();
  const Eigen::VectorXd& x = beam.stations();
  const Index elements = beam.element_count();
  double force = 0.0, moment = 0.0, total = load_scale_;  // moment about x_0
  double mass = 0.0, mass_moment = 0.0;
  for (Index e = 0; e < elements; ++e) {
    const double length = beam.element_length(e), xm = 0.5 * (x(e) + x(e + 1));
    const double f = loads_.distributed(e) * length;
    force += f;
    moment += f * (xm - x(0)) + loads_.distributed_slope(e) * length * length * length / 12.0;
    mass += element_mass_(e);
    mass_moment += element_mass_(e) * xm + element_moment_(e);
  }
  const Index points = mass_points_ + block_points_;
  for (Index i = slab_points_; i < slab_points_ + points; ++i) {
    force += loads_.point_forces(i);
    moment += loads_.point_forces(i) * (loads_.point_positions(i) - x(0));
    total += std::abs(loads_.point_forces(i));
  }
  for (Index i = 0; i < mass_points_; ++i) {
    mass += point_m_(i);
    mass_moment += point_m_(i) * point_x_(i);
  }
  load_imbalance_ = total > 0.0 ? std::abs(force) / total : 0.0;
  if (!apply || !(mass > 0.0)) return;
  const double x_g = mass_moment / mass;
  double inertia = 0.0;
  for (Index e = 0; e < elements; ++e) {
    const double length = beam.element_length(e), d = 0.5 * (x(e) + x(e + 1)) - x_g;
    inertia += element_mass_(e) * (d * d + length * length / 12.0) + 2.0 * element_moment_(e) * d;
  }
  for (Index i = 0; i < mass_points_; ++i) {
    const double d = point_x_(i) - x_g;
    inertia += point_m_(i) * d * d;
  }
  relief_a_ = force / mass;
  relief_alpha_ = inertia > 0.0 ? (moment - force * (x_g - x(0))) / inertia : 0.0;
  apply_relief(x_g);
}

void GirderSolver::apply_relief(double x_g) {
  const structure::BeamModel& beam = solver_.model();
  const Eigen::VectorXd& x = beam.stations();
  const double a_g = relief_a_, alpha = relief_alpha_;
  for (Index e = 0; e < beam.element_count(); ++e) {
    const double length = beam.element_length(e), xm = 0.5 * (x(e) + x(e + 1));
    const double a = a_g + alpha * (xm - x_g);
    // −m_e a at the element's mass centroid (uniform + linear parts), and −μ α (x − x_m).
    const double f = -element_mass_(e) * a;
    const double about_mid = -element_moment_(e) * a - element_mass_(e) * alpha * length * length / 12.0;
    loads_.distributed(e) += f / length;
    loads_.distributed_slope(e) += 12.0 * about_mid / (length * length * length);
  }
  for (Index i = 0; i < mass_points_; ++i) {
    const double d = point_x_(i) - x_g;
    loads_.point_forces(slab_points_ + i) -= point_m_(i) * (a_g + alpha * d);
  }
}

void GirderSolver::update_tangent(const GirderLoadState& s) {
  const structure::BeamModel& beam = solver_.model();
  const Index elements = beam.element_count();
  springs_.setZero();
  for (Index e = 0; e < elements; ++e) {
    const double k = s.rho * s.g * s.hull->slab[static_cast<std::size_t>(e)].area;
    springs_(e) += 0.5 * k;
    springs_(e + 1) += 0.5 * k;
  }
  if (s.blocks != nullptr) {
    for (Index i = 0; i < block_points_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (block_station_(i) >= 0 && s.blocks->in_contact[k]) {
        springs_(block_station_(i)) += s.blocks->normal_stiffness[k];
      }
    }
  }
  const double floor = 1e-3 * factored_springs_.mean();
  bool drifted = solver_.factorization_count() <= 1 && springs_.maxCoeff() > 0.0;
  for (Index j = 0; j < springs_.size() && !drifted; ++j) {
    drifted = std::abs(springs_(j) - factored_springs_(j)) > 0.25 * factored_springs_(j) + floor;
  }
  if (drifted) {
    solver_.set_node_springs(springs_);
    factored_springs_ = springs_;
  }
}

void GirderSolver::set_tangent_springs(const Eigen::Ref<const Eigen::VectorXd>& springs) {
  if (springs.size() != factored_springs_.size() || !springs.allFinite()) {
    throw InputError("girder tangent springs: " + std::to_string(springs.size()) +
                     " values; expected one finite value per station (" +
                     std::to_string(factored_springs_.size()) + ")");
  }
  if (springs == factored_springs_) return;
  // The same matrix as when it was factorised: the same factor, bit for bit.
  solver_.set_node_springs(springs);
  factored_springs_ = springs;
}

double GirderSolver::solve(double relaxation) {
  solver_.solve(loads_, workspace_);
  return take_solution(relaxation);
}

double GirderSolver::complete(double relaxation) {
  solver_.complete(workspace_, true);
  return take_solution(relaxation);
}

double GirderSolver::take_solution(double relaxation) {
  const Eigen::VectorXd& w = workspace_.result().deflection;
  const double change = (w - deflection_).cwiseAbs().maxCoeff();
  if (model_->coupling == GirderCoupling::kTwoWay) {
    const Eigen::VectorXd& u = workspace_.displacement();
    if (relaxation < 1.0) {
      relaxed_ = deflection_ + relaxation * (w - deflection_);
      for (Index d = 1; d < u.size(); d += 2) {
        displacement_(d) += relaxation * (u(d) - displacement_(d));
      }
      set_deflection(relaxed_);
    } else {
      for (Index d = 1; d < u.size(); d += 2) displacement_(d) = u(d);
      set_deflection(w);
    }
  }
  return change;
}

void GirderSolver::set_displacement(const Eigen::Ref<const Eigen::VectorXd>& u) {
  if (u.size() != displacement_.size() || !u.allFinite()) {
    throw InputError("girder displacement: " + std::to_string(u.size()) +
                     " values; expected two finite values (w, rotation) per station (" +
                     std::to_string(displacement_.size()) + ")");
  }
  for (Index d = 1; d < u.size(); d += 2) displacement_(d) = u(d);
  set_deflection(u(Eigen::seq(0, u.size() - 2, 2)));
}

std::size_t GirderSolver::load_values_size() const {
  return static_cast<std::size_t>(2 * loads_.distributed.size() + 2 * loads_.point_forces.size());
}

void GirderSolver::append_load_values(std::vector<double>& out) const {
  for (const Eigen::VectorXd* v : {&loads_.distributed, &loads_.distributed_slope,
                                   &loads_.point_positions, &loads_.point_forces}) {
    out.insert(out.end(), v->data(), v->data() + v->size());
  }
}

void GirderSolver::set_load_values(const double* values) {
  for (Eigen::VectorXd* v : {&loads_.distributed, &loads_.distributed_slope,
                             &loads_.point_positions, &loads_.point_forces}) {
    v->operator=(Eigen::Map<const Eigen::VectorXd>(values, v->size()));
    values += v->size();
  }
}

void GirderSolver::locate(double px, Index& element, double& xi) const {
  const structure::BeamModel& beam = solver_.model();
  const Eigen::VectorXd& x = beam.stations();
  const double p = std::clamp(px, x(0), x(x.size() - 1));
  element = element_at(x, p);
  xi = std::clamp((p - x(element)) / beam.element_length(element), 0.0, 1.0);
}

double GirderSolver::deflection_at(double px) const {
  Index e = 0;
  double xi = 0.0;
  locate(px, e, xi);
  const structure::BeamModel& beam = solver_.model();
  const double homogeneous = beam.shape_functions(e, xi).dot(displacement_.segment<4>(2 * e));
  // The element's own loads (of the last assembly) bend it between its nodes too.
  const structure::SectionProperties& section = beam.sections()[static_cast<std::size_t>(e)];
  const double x0 = beam.stations()(e), length = beam.element_length(e);
  structure::ClampedElementDeflection own(
      length, section.bending_stiffness(),
      beam.theory() == structure::BeamTheory::kEulerBernoulli
          ? std::numeric_limits<double>::infinity()
          : section.shear_stiffness(),
      xi * length);
  own.add_uniform(loads_.distributed(e));
  own.add_slope(loads_.distributed_slope(e));
  for (Index i = 0; i < loads_.point_positions.size(); ++i) {
    const double a = loads_.point_positions(i) - x0;
    if (a > 0.0 && a < length) own.add_point(a, loads_.point_forces(i));
  }
  return homogeneous + own.value();
}

void GirderSolver::buoyancy_springs(const GirderLoadState& s,
                                    Eigen::Ref<Eigen::VectorXd> out) const {
  out.setZero();
  for (Index e = 0; e < solver_.model().element_count(); ++e) {
    const double k = s.rho * s.g * s.hull->slab[static_cast<std::size_t>(e)].area;
    out(e) += 0.5 * k;
    out(e + 1) += 0.5 * k;
  }
}

void GirderSolver::outputs(GirderOutputs& out) const {
  const structure::BeamResult& r = workspace_.result();
  out.deflection = r.chord_deflection;
  out.shear_force = r.shear_force;
  out.bending_moment = r.bending_moment;
  out.stress_deck = r.stress_deck;
  out.stress_bottom = r.stress_bottom;
  out.load_imbalance = load_imbalance_;
  out.iterations = iterations;
}

}  // namespace floatdock::simulation
