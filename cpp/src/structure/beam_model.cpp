// Timoshenko beam FE of the dock girder (formulas and conventions in beam_model.hpp).
#include "floatdock/structure/beam_model.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace floatdock::structure {
namespace {

using Eigen::Index;

// 4-point Gauss–Legendre rule on [0, 1] (exact to degree 7).
constexpr int kGaussPoints = 4;
const double kGaussXi[kGaussPoints] = {0.5 - 0.5 * 0.8611363115940526,
                                       0.5 - 0.5 * 0.3399810435848563,
                                       0.5 + 0.5 * 0.3399810435848563,
                                       0.5 + 0.5 * 0.8611363115940526};
const double kGaussWeight[kGaussPoints] = {0.5 * 0.3478548451374538, 0.5 * 0.6521451548625461,
                                           0.5 * 0.6521451548625461, 0.5 * 0.3478548451374538};

Eigen::Vector4d shape(double phi, double length, double xi) {
  const double mu = 1.0 / (1.0 + phi);
  const double xi2 = xi * xi;
  const double xi3 = xi2 * xi;
  return Eigen::Vector4d(mu * (1.0 - 3.0 * xi2 + 2.0 * xi3 + phi * (1.0 - xi)),
                         length * mu * (xi - 2.0 * xi2 + xi3 + 0.5 * phi * (xi - xi2)),
                         mu * (3.0 * xi2 - 2.0 * xi3 + phi * xi),
                         length * mu * (-xi2 + xi3 + 0.5 * phi * (xi2 - xi)));
}

// Stations as the last index with x_j <= x (clamped to [0, n - 1]): the element holding x with
// the rule x_e < x <= x_{e+1} (element 0 also takes x = x_0).
Index element_of(const Eigen::VectorXd& x, double position) {
  const double* begin = x.data();
  const double* end = begin + x.size();
  const double* it = std::lower_bound(begin, end, position);  // first x_j >= position
  Index e = static_cast<Index>(it - begin) - 1;
  return std::clamp<Index>(e, 0, x.size() - 2);
}

// Fields are C strings so that the checks allocate nothing unless they throw.
void require_size(const char* field, Index size, Index expected, bool allow_empty) {
  if (size == expected || (allow_empty && size == 0)) return;
  throw InputError(std::string(field) + ": " + std::to_string(size) + " entries; expected " +
                   std::to_string(expected) + (allow_empty ? " (or none)" : ""));
}

void require_all_finite(const char* field, const Eigen::VectorXd& v) {
  for (Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw InputError(std::string(field) + "[" + std::to_string(i) + "]: " + format_number(v(i)) +
                       " is not finite; expected a finite number");
    }
  }
}

}  // namespace

const char* to_string(BeamSupport support) {
  switch (support) {
    case BeamSupport::kChord:
      return "chord";
    case BeamSupport::kClamped:
      return "clamped";
    case BeamSupport::kFoundation:
      return "foundation";
  }
  return "?";
}

BeamSupport beam_support_from_string(const std::string& field, const std::string& text) {
  if (text == "chord") return BeamSupport::kChord;
  if (text == "clamped") return BeamSupport::kClamped;
  if (text == "foundation") return BeamSupport::kFoundation;
  throw InputError(field + ": '" + text + "'; expected 'chord', 'clamped' or 'foundation'");
}

const char* to_string(BeamTheory theory) {
  return theory == BeamTheory::kTimoshenko ? "timoshenko" : "euler_bernoulli";
}

BeamTheory beam_theory_from_string(const std::string& field, const std::string& text) {
  if (text == "timoshenko") return BeamTheory::kTimoshenko;
  if (text == "euler_bernoulli") return BeamTheory::kEulerBernoulli;
  throw InputError(field + ": '" + text + "'; expected 'timoshenko' or 'euler_bernoulli'");
}

const char* to_string(InertiaRelief relief) {
  return relief == InertiaRelief::kNone ? "none" : "rigid_body";
}

InertiaRelief inertia_relief_from_string(const std::string& field, const std::string& text) {
  if (text == "none") return InertiaRelief::kNone;
  if (text == "rigid_body") return InertiaRelief::kRigidBody;
  throw InputError(field + ": '" + text + "'; expected 'none' or 'rigid_body'");
}

BeamModel::BeamModel(const Eigen::Ref<const Eigen::VectorXd>& stations,
                     const std::vector<SectionProperties>& sections,
                     const Eigen::Ref<const Eigen::VectorXd>& foundation_stiffness,
                     BeamSupport support, BeamTheory theory)
    : stations_(stations), support_(support), theory_(theory) {
  const Index nodes = stations_.size();
  if (nodes < 2) {
    throw InputError("stations: " + std::to_string(nodes) +
                     " entries; expected at least 2 (one element)");
  }
  require_all_finite("stations (m)", stations_);
  for (Index j = 0; j + 1 < nodes; ++j) {
    if (!(stations_(j + 1) > stations_(j))) {
      throw InputError("stations[" + std::to_string(j + 1) + "]: " +
                       format_number(stations_(j + 1)) + " m; expected > stations[" +
                       std::to_string(j) + "] = " + format_number(stations_(j)) +
                       " m (strictly increasing)");
    }
  }
  const Index elements = nodes - 1;
  const auto n_el = static_cast<std::size_t>(elements);
  if (sections.size() != 1 && sections.size() != n_el) {
    throw InputError("sections: " + std::to_string(sections.size()) + " entries; expected 1 or " +
                     std::to_string(elements) + " (one per element)");
  }
  for (std::size_t i = 0; i < sections.size(); ++i) {
    check_section_properties("sections[" + std::to_string(i) + "]", sections[i]);
  }
  sections_ = sections.size() == 1 ? std::vector<SectionProperties>(n_el, sections[0]) : sections;
  if (foundation_stiffness.size() == 0) {
    foundation_ = Eigen::VectorXd::Zero(elements);
  } else if (foundation_stiffness.size() == 1) {
    foundation_ = Eigen::VectorXd::Constant(elements, foundation_stiffness(0));
  } else {
    require_size("foundation_stiffness", foundation_stiffness.size(), elements, true);
    foundation_ = foundation_stiffness;
  }
  for (Index e = 0; e < elements; ++e) {
    const double k = foundation_(e);
    if (!std::isfinite(k) || k < 0.0) {
      throw InputError("foundation_stiffness[" + std::to_string(e) + "]: " + format_number(k) +
                       " N/m²; expected a finite value >= 0");
    }
  }
  if (support_ == BeamSupport::kFoundation && !(foundation_.maxCoeff() > 0.0)) {
    throw InputError(
        "support: 'foundation' without foundation stiffness; expected k > 0 on some element "
        "(or support 'chord' / 'clamped')");
  }

  phi_.resize(elements);
  element_stiffness_.resize(n_el);
  for (Index e = 0; e < elements; ++e) {
    const SectionProperties& s = sections_[static_cast<std::size_t>(e)];
    const double L = element_length(e);
    const double ei = s.bending_stiffness();
    const double phi = theory_ == BeamTheory::kTimoshenko
                           ? 12.0 * ei / (s.shear_stiffness() * L * L)
                           : 0.0;
    phi_(e) = phi;
    const double c = ei / ((1.0 + phi) * L * L * L);
    Eigen::Matrix4d k;
    k << 12.0, 6.0 * L, -12.0, 6.0 * L,                                   //
        6.0 * L, (4.0 + phi) * L * L, -6.0 * L, (2.0 - phi) * L * L,      //
        -12.0, -6.0 * L, 12.0, -6.0 * L,                                  //
        6.0 * L, (2.0 - phi) * L * L, -6.0 * L, (4.0 + phi) * L * L;
    k *= c;
    if (foundation_(e) > 0.0) {
      for (int g = 0; g < kGaussPoints; ++g) {
        const Eigen::Vector4d n = shape(phi, L, kGaussXi[g]);
        k.noalias() += (foundation_(e) * kGaussWeight[g] * L) * (n * n.transpose());
      }
    }
    element_stiffness_[static_cast<std::size_t>(e)] = k;
  }

  modulus_deck_.resize(nodes);
  modulus_bottom_.resize(nodes);
  for (Index j = 0; j < nodes; ++j) {
    const auto& left = sections_[static_cast<std::size_t>(std::max<Index>(j - 1, 0))];
    const auto& right = sections_[static_cast<std::size_t>(std::min<Index>(j, elements - 1))];
    modulus_deck_(j) = std::min(left.section_modulus_deck, right.section_modulus_deck);
    modulus_bottom_(j) = std::min(left.section_modulus_bottom, right.section_modulus_bottom);
  }

  reduced_index_.setZero(2 * nodes);
  if (support_ == BeamSupport::kChord) {
    reduced_index_(0) = -1;
    reduced_index_(2 * (nodes - 1)) = -1;
  } else if (support_ == BeamSupport::kClamped) {
    reduced_index_(0) = -1;
    reduced_index_(1) = -1;
  }
  Index next = 0;
  for (Index d = 0; d < 2 * nodes; ++d) {
    if (reduced_index_(d) == 0) reduced_index_(d) = next++;
  }
  reduced_size_ = next;
}

Eigen::Vector4d BeamModel::shape_functions(Index e, double xi) const {
  return shape(phi_(e), element_length(e), xi);
}

Eigen::SparseMatrix<double> BeamModel::reduced_stiffness() const {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(16 * element_count()));
  for (Index e = 0; e < element_count(); ++e) {
    const Eigen::Matrix4d& k = element_stiffness(e);
    for (int a = 0; a < 4; ++a) {
      const Index ra = reduced_index_(2 * e + a);
      if (ra < 0) continue;
      for (int b = 0; b < 4; ++b) {
        const Index rb = reduced_index_(2 * e + b);
        if (rb < 0) continue;
        entries.emplace_back(static_cast<int>(ra), static_cast<int>(rb), k(a, b));
      }
    }
  }
  Eigen::SparseMatrix<double> K(reduced_size_, reduced_size_);
  K.setFromTriplets(entries.begin(), entries.end());
  K.makeCompressed();
  return K;
}

BeamWorkspace::BeamWorkspace(const BeamModel& model) {
  const Index nodes = model.node_count();
  const Index elements = model.element_count();
  BeamResult& r = result_;
  for (Eigen::VectorXd* v :
       {&r.deflection, &r.chord_deflection, &r.rotation, &r.shear_force, &r.bending_moment,
        &r.shear_force_from_elements, &r.bending_moment_from_elements, &r.stress_deck,
        &r.stress_bottom}) {
    v->setZero(nodes);
  }
  r.reactions.setZero(2 * nodes - model.reduced_size());
  rhs_.setZero(model.reduced_size());
  solution_.setZero(model.reduced_size());
  displacement_.setZero(2 * nodes);
  element_load_.setZero(4, elements);
  element_force_.setZero(4, elements);
  element_resultant_.setZero(elements);
  element_moment_.setZero(elements);
  point_force_in_element_.setZero(elements);
  point_moment_in_element_.setZero(elements);
  nodal_reaction_.setZero(2 * nodes);
}

BeamSolver::BeamSolver(BeamModel model)
    : model_(std::move(model)), factor_(SparseCholeskyOptions{}) {
  factorize_current(true);
}

FactorStatus BeamSolver::refactorize(BeamModel model) {
  const bool same_pattern = model.support() == model_.support() &&
                            model.node_count() == model_.node_count();
  model_ = std::move(model);
  factorize_current(!same_pattern);
  return status_;
}

void BeamSolver::factorize_current(bool analyze) {
  stiffness_ = model_.reduced_stiffness();
  tangent_ = stiffness_;
  // The value slot of each free w_j's diagonal entry (the pattern always holds the diagonal).
  diagonal_slot_.setConstant(model_.node_count(), -1);
  for (Index j = 0; j < model_.node_count(); ++j) {
    const Index r = model_.reduced_index(2 * j);
    if (r < 0) continue;
    for (Index p = stiffness_.outerIndexPtr()[r]; p < stiffness_.outerIndexPtr()[r + 1]; ++p) {
      if (stiffness_.innerIndexPtr()[p] == r) diagonal_slot_(j) = p;
    }
  }
  if (springs_.size() != model_.node_count()) springs_.setZero(model_.node_count());
  if (analyze || !factor_.analyzed()) {
    factor_.analyze(stiffness_);
    ++analyses_;
  }
  factorize_with_springs();
}

void BeamSolver::factorize_with_springs() {
  std::copy(stiffness_.valuePtr(), stiffness_.valuePtr() + stiffness_.nonZeros(),
            tangent_.valuePtr());
  for (Index j = 0; j < model_.node_count(); ++j) {
    if (diagonal_slot_(j) >= 0) tangent_.valuePtr()[diagonal_slot_(j)] += springs_(j);
  }
  status_ = factor_.factorize(tangent_);
  ++factorizations_;
  if (status_ == FactorStatus::kSuccess) {
    // Warm-up solve: allocates the factorisation's persistent solve buffers now, so that
    // solve() allocates nothing.
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_.reduced_size());
    factor_.solve(zero, zero);
  }
}

FactorStatus BeamSolver::set_node_springs(const Eigen::Ref<const Eigen::VectorXd>& springs) {
  require_size("node springs", springs.size(), model_.node_count(), false);
  require_all_finite("node springs (N/m)", springs);
  if (springs.size() > 0 && springs.minCoeff() < 0.0) {
    throw InputError("node springs: " + format_number(springs.minCoeff()) +
                     " N/m; expected values >= 0");
  }
  springs_ = springs;
  factorize_with_springs();
  return status_;
}

void BeamSolver::solve(const BeamLoads& loads, BeamWorkspace& ws) {
  if (status_ != FactorStatus::kSuccess) {
    throw InputError(std::string("BeamSolver::solve: no usable factorisation (status ") +
                     to_string(status_) + "): " + factor_.message());
  }
  prepare(loads, ws);
  factor_.solve(ws.rhs_, ws.solution_);
  complete(ws);
}

void BeamSolver::prepare(const BeamLoads& loads, BeamWorkspace& ws) const {
  const BeamModel& m = model_;
  const Index nodes = m.node_count();
  const Index elements = m.element_count();
  const Eigen::VectorXd& x = m.stations();
  if (ws.displacement_.size() != 2 * nodes || ws.rhs_.size() != m.reduced_size()) {
    throw InputError("workspace: sized for " + std::to_string(ws.displacement_.size() / 2) +
                     " nodes; expected a BeamWorkspace of this solver's model (" +
                     std::to_string(nodes) + " nodes)");
  }
  // --- validate the loads ---
  require_size("distributed", loads.distributed.size(), elements, true);
  require_all_finite("distributed (N/m)", loads.distributed);
  require_size("distributed_slope", loads.distributed_slope.size(), elements, true);
  require_all_finite("distributed_slope (N/m2)", loads.distributed_slope);
  const bool sloped = loads.distributed_slope.size() > 0;
  require_size("point_forces", loads.point_forces.size(), loads.point_positions.size(), false);
  require_all_finite("point_positions (m)", loads.point_positions);
  require_all_finite("point_forces (N)", loads.point_forces);
  const double span = x(nodes - 1) - x(0);
  const double tolerance = 1e-12 * std::max(span, std::abs(x(0)) + std::abs(x(nodes - 1)));
  for (Index i = 0; i < loads.point_positions.size(); ++i) {
    const double p = loads.point_positions(i);
    if (p < x(0) - tolerance || p > x(nodes - 1) + tolerance) {
      throw InputError("point_positions[" + std::to_string(i) + "]: " + format_number(p) +
                       " m; expected within the stations [" + format_number(x(0)) + ", " +
                       format_number(x(nodes - 1)) + "] m");
    }
  }
  const bool relief = loads.inertia_relief == InertiaRelief::kRigidBody;
  if (relief) {
    require_size("mass_per_length", loads.mass_per_length.size(), elements, false);
    require_all_finite("mass_per_length (kg/m)", loads.mass_per_length);
    if (loads.mass_per_length.minCoeff() < 0.0 || !(loads.mass_per_length.maxCoeff() > 0.0)) {
      throw InputError(
          "mass_per_length: expected values >= 0 (kg/m) with a positive total for the "
          "rigid-body inertia relief");
    }
  }

  BeamResult& r = ws.result_;
  // --- net applied load (about x_0) ---
  double net_force = 0.0;
  double net_moment = 0.0;
  if (loads.distributed.size() > 0) {
    for (Index e = 0; e < elements; ++e) {
      const double L = m.element_length(e);
      const double f = loads.distributed(e) * L;
      net_force += f;
      net_moment += f * (0.5 * (x(e) + x(e + 1)) - x(0));
    }
  }
  if (sloped) {
    for (Index e = 0; e < elements; ++e) {
      const double L = m.element_length(e);
      net_moment += loads.distributed_slope(e) * L * L * L / 12.0;
    }
  }
  for (Index i = 0; i < loads.point_positions.size(); ++i) {
    net_force += loads.point_forces(i);
    net_moment += loads.point_forces(i) * (loads.point_positions(i) - x(0));
  }
  r.net_force = net_force;
  r.net_moment = net_moment;

  // --- rigid-body relief: a(x) = a_G + α (x − x_G) ---
  double a_g = 0.0;
  double alpha = 0.0;
  double x_g = x(0);
  if (relief) {
    double mass = 0.0;
    double mass_moment = 0.0;
    for (Index e = 0; e < elements; ++e) {
      const double me = loads.mass_per_length(e) * m.element_length(e);
      mass += me;
      mass_moment += me * 0.5 * (x(e) + x(e + 1));
    }
    x_g = mass_moment / mass;
    double inertia = 0.0;
    for (Index e = 0; e < elements; ++e) {
      const double L = m.element_length(e);
      const double d = 0.5 * (x(e) + x(e + 1)) - x_g;
      inertia += loads.mass_per_length(e) * (L * L * L / 12.0 + L * d * d);
    }
    a_g = net_force / mass;
    const double moment_g = net_moment - net_force * (x_g - x(0));
    alpha = inertia > 0.0 ? moment_g / inertia : 0.0;
  }
  r.relief_acceleration = a_g;
  r.relief_angular_acceleration = alpha;

  // --- consistent element loads and exact element resultants (without point loads) ---
  ws.point_force_in_element_.setZero();
  ws.point_moment_in_element_.setZero();
  double point_at_start = 0.0;
  for (Index e = 0; e < elements; ++e) {
    const double L = m.element_length(e);
    const double q = loads.distributed.size() > 0 ? loads.distributed(e) : 0.0;
    double uniform = q;
    double slope = sloped ? loads.distributed_slope(e) : 0.0;  // p(x) = p_c + slope (x − x_c)
    if (relief) {
      const double mu = loads.mass_per_length(e);
      const double xc = 0.5 * (x(e) + x(e + 1));
      uniform += -mu * (a_g + alpha * (xc - x_g));
      slope += -mu * alpha;
    }
    Eigen::Vector4d f(0.5 * uniform * L, uniform * L * L / 12.0, 0.5 * uniform * L,
                      -uniform * L * L / 12.0);
    if (slope != 0.0) {
      // Linear part slope·(x − x_c): consistent vector by Gauss (exact, degree 4).
      for (int g = 0; g < kGaussPoints; ++g) {
        f.noalias() += (slope * (kGaussXi[g] - 0.5) * L * kGaussWeight[g] * L) *
                       m.shape_functions(e, kGaussXi[g]);
      }
    }
    ws.element_load_.col(e) = f;
    // Exact resultant and first moment about x_e of the distributed + relief load.
    ws.element_resultant_(e) = uniform * L;
    ws.element_moment_(e) = uniform * L * L / 2.0 + slope * L * L * L / 12.0;
  }
  for (Index i = 0; i < loads.point_positions.size(); ++i) {
    const double p = std::clamp(loads.point_positions(i), x(0), x(nodes - 1));
    const double force = loads.point_forces(i);
    const Index e = element_of(x, p);
    const double xi = std::clamp((p - x(e)) / m.element_length(e), 0.0, 1.0);
    ws.element_load_.col(e).noalias() += force * m.shape_functions(e, xi);
    if (p <= x(0)) {
      point_at_start += force;
    } else {
      ws.point_force_in_element_(e) += force;
      ws.point_moment_in_element_(e) += force * (x(e + 1) - p);
    }
  }

  // --- assemble, solve, expand ---
  ws.rhs_.setZero();
  for (Index e = 0; e < elements; ++e) {
    for (int a = 0; a < 4; ++a) {
      const Index ra = m.reduced_index(2 * e + a);
      if (ra >= 0) ws.rhs_(ra) += ws.element_load_(a, e);
    }
  }
  ws.point_at_start_ = point_at_start;
}

void BeamSolver::complete(BeamWorkspace& ws, bool statics_reactions) const {
  const BeamModel& m = model_;
  const Index nodes = m.node_count();
  const Index elements = m.element_count();
  const Eigen::VectorXd& x = m.stations();
  const double span = x(nodes - 1) - x(0);
  const double point_at_start = ws.point_at_start_;
  BeamResult& r = ws.result_;
  for (Index d = 0; d < 2 * nodes; ++d) {
    const Index rd = m.reduced_index(d);
    ws.displacement_(d) = rd >= 0 ? ws.solution_(rd) : 0.0;
  }

  // --- element end forces g_e = K_e u_e − f_e, reactions, foundation loads ---
  ws.nodal_reaction_.setZero();
  for (Index e = 0; e < elements; ++e) {
    const auto u = ws.displacement_.segment<4>(2 * e);
    ws.element_force_.col(e).noalias() = m.element_stiffness(e) * u;
    ws.element_force_.col(e) -= ws.element_load_.col(e);
    ws.nodal_reaction_.segment<4>(2 * e) += ws.element_force_.col(e);
    const double k = m.foundation_stiffness()(e);
    if (k > 0.0) {
      // Foundation reaction −k w: its consistent nodal vector −K_f u carries the exact
      // resultant and moment of −k w_h over the element (w_h the FE interpolation).
      const double L = m.element_length(e);
      Eigen::Vector4d f_found = Eigen::Vector4d::Zero();
      for (int g = 0; g < kGaussPoints; ++g) {
        const Eigen::Vector4d n = m.shape_functions(e, kGaussXi[g]);
        f_found.noalias() -= (k * kGaussWeight[g] * L * n.dot(u)) * n;
      }
      ws.element_resultant_(e) += f_found(0) + f_found(2);
      ws.element_moment_(e) += f_found(2) * L + f_found(1) + f_found(3);
    }
  }
  {
    Index c = 0;
    for (Index d = 0; d < 2 * nodes; ++d) {
      if (m.reduced_index(d) < 0) {
        r.reactions(c++) = ws.nodal_reaction_(d);
      } else {
        // Free DOF: no reaction (the elements' sum is an equilibrium residual), except the
        // force −k_j w_j of a node spring on the deflection.
        ws.nodal_reaction_(d) = d % 2 == 0 ? -springs_(d / 2) * ws.displacement_(d) : 0.0;
      }
    }
  }
  if (statics_reactions && m.support() == BeamSupport::kChord) {
    // R₀ + R_n + F = 0 and R_n L + M₀ = 0 (moments about x₀; the node springs' forces count
    // as loads).
    double force = r.net_force, moment = r.net_moment;
    for (Index j = 0; j < nodes; ++j) {
      const double f = ws.nodal_reaction_(2 * j);
      if (m.reduced_index(2 * j) >= 0) {
        force += f;
        moment += f * (x(j) - x(0));
      }
    }
    const double end = -moment / span, start = -force - end;
    ws.nodal_reaction_(0) = r.reactions(0) = start;
    ws.nodal_reaction_(2 * (nodes - 1)) = r.reactions(1) = end;
  }

  // --- displacements out ---
  for (Index j = 0; j < nodes; ++j) {
    r.deflection(j) = ws.displacement_(2 * j);
    r.rotation(j) = ws.displacement_(2 * j + 1);
  }
  const double w0 = r.deflection(0);
  const double wn = r.deflection(nodes - 1);
  for (Index j = 0; j < nodes; ++j) {
    r.chord_deflection(j) = r.deflection(j) - (w0 + (wn - w0) * (x(j) - x(0)) / span);
  }

  // --- section forces by direct integration of the loads and reactions (right limits) ---
  double shear = point_at_start + ws.nodal_reaction_(0);
  double moment = -ws.nodal_reaction_(1);
  r.shear_force(0) = shear;
  r.bending_moment(0) = moment;
  for (Index e = 0; e < elements; ++e) {
    const double L = m.element_length(e);
    moment += shear * L + ws.element_resultant_(e) * L - ws.element_moment_(e) +
              ws.point_moment_in_element_(e) - ws.nodal_reaction_(2 * (e + 1) + 1);
    shear += ws.element_resultant_(e) + ws.point_force_in_element_(e) +
             ws.nodal_reaction_(2 * (e + 1));
    r.shear_force(e + 1) = shear;
    r.bending_moment(e + 1) = moment;
  }
  // --- the same from the element end forces ---
  r.shear_force_from_elements(0) = ws.element_force_(0, 0) + point_at_start;
  r.bending_moment_from_elements(0) = -ws.element_force_(1, 0);
  for (Index j = 1; j < nodes; ++j) {
    r.shear_force_from_elements(j) = -ws.element_force_(2, j - 1) + ws.nodal_reaction_(2 * j);
    r.bending_moment_from_elements(j) =
        ws.element_force_(3, j - 1) - ws.nodal_reaction_(2 * j + 1);
  }

  // --- stresses and extremes ---
  r.max_sagging_moment = 0.0;
  r.max_sagging_x = x(0);
  r.max_hogging_moment = 0.0;
  r.max_hogging_x = x(0);
  r.max_chord_deflection = 0.0;
  r.max_chord_deflection_x = x(0);
  for (Index j = 0; j < nodes; ++j) {
    const double mj = r.bending_moment(j);
    r.stress_deck(j) = -mj / m.station_section_modulus_deck()(j);
    r.stress_bottom(j) = mj / m.station_section_modulus_bottom()(j);
    if (mj > r.max_sagging_moment) {
      r.max_sagging_moment = mj;
      r.max_sagging_x = x(j);
    }
    if (-mj > r.max_hogging_moment) {
      r.max_hogging_moment = -mj;
      r.max_hogging_x = x(j);
    }
    if (std::abs(r.chord_deflection(j)) > r.max_chord_deflection) {
      r.max_chord_deflection = std::abs(r.chord_deflection(j));
      r.max_chord_deflection_x = x(j);
    }
  }
}

ClampedElementDeflection::ClampedElementDeflection(double length, double bending_stiffness,
                                                   double shear_stiffness, double x)
    : l_(length),
      ei_(bending_stiffness),
      c_(std::isfinite(shear_stiffness) ? bending_stiffness / shear_stiffness : 0.0),
      x_(std::clamp(x, 0.0, length)) {}

void ClampedElementDeflection::add_uniform(double q) {
  const double l = l_, x = x_;
  q1l_ += q * l * l / 2.0;
  q2l_ += q * l * l * l / 6.0;
  q3l_ += q * l * l * l * l / 24.0;
  q1x_ += q * x * x / 2.0;
  q3x_ += q * x * x * x * x / 24.0;
}

void ClampedElementDeflection::add_slope(double s) {
  // q(x) = s (x − l/2): Q = s (x²/2 − l x/2), ∫Q = s (x³/6 − l x²/4), ∫∫Q = s (x⁴/24 − l x³/12),
  // ∫∫∫Q = s (x⁵/120 − l x⁴/48).
  auto q1 = [&](double x) { return s * (x * x * x / 6.0 - l_ * x * x / 4.0); };
  auto q2 = [&](double x) { return s * (x * x * x * x / 24.0 - l_ * x * x * x / 12.0); };
  auto q3 = [&](double x) {
    return s * (x * x * x * x * x / 120.0 - l_ * x * x * x * x / 48.0);
  };
  q1l_ += q1(l_);
  q2l_ += q2(l_);
  q3l_ += q3(l_);
  q1x_ += q1(x_);
  q3x_ += q3(x_);
}

void ClampedElementDeflection::add_point(double a, double force) {
  // Q = P H(x − a): ∫Q = P (x − a)₊, ∫∫Q = P (x − a)₊² / 2, ∫∫∫Q = P (x − a)₊³ / 6.
  const double dl = std::max(l_ - a, 0.0), dx = std::max(x_ - a, 0.0);
  q1l_ += force * dl;
  q2l_ += force * dl * dl / 2.0;
  q3l_ += force * dl * dl * dl / 6.0;
  q1x_ += force * dx;
  q3x_ += force * dx * dx * dx / 6.0;
}

double ClampedElementDeflection::value() const {
  // [l, l²/2; l²/2, l³/6 − c l] (M₀, V₀) = (−∫∫Q(l), −∫∫∫Q(l) + c ∫Q(l)), with E I folded in.
  const double l = l_, c = c_, x = x_;
  const double a11 = l, a12 = l * l / 2.0, a22 = l * l * l / 6.0 - c * l;
  const double b1 = -q2l_, b2 = -q3l_ + c * q1l_;
  const double det = a11 * a22 - a12 * a12;
  const double m0 = (b1 * a22 - a12 * b2) / det, v0 = (a11 * b2 - a12 * b1) / det;
  // E I w(x) = M₀ x²/2 + V₀ x³/6 + ∫∫∫Q(x) − c (V₀ x + ∫Q(x)).
  return (m0 * x * x / 2.0 + v0 * x * x * x / 6.0 + q3x_ - c * (v0 * x + q1x_)) / ei_;
}

}  // namespace floatdock::structure
