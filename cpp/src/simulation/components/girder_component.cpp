#include "floatdock/simulation/components/girder_component.hpp"

#include <cmath>
#include <limits>
#include <cstdio>
#include <string>

#include "floatdock/core/errors.hpp"
#include "floatdock/hydrostatics/floating_pose.hpp"

namespace floatdock::simulation {

namespace {

const hydrostatics::TankSet kNoTanks;
// The largest change of a block's force (N) at which the joint iteration has converged.
constexpr double kLinkForceTolerance = 1.0;
const std::vector<hydrostatics::TankState> kNoWater;

}  // namespace

GirderComponent::GirderComponent(const CoupledModel& model, CouplingContext& context)
    : model_(model),
      two_way_(model.girder->coupling == GirderCoupling::kTwoWay),
      girder_(*model.girder, model.dock.sections.stations, model.tanks, model.blocks,
              static_cast<Eigen::Index>(model.cranes.size())),
      base_(girder_.deflection()) {
  if (two_way_) {
    context.station_offsets = &girder_.deflection();
    context.block_offsets = &girder_.block_offsets();
  }
  if (!model.vessel || !model.vessel->girder) return;
  vessel_model_ = *model.vessel->girder;
  vessel_model_->coupling = model.girder->coupling;
  vessel_ = std::make_unique<GirderSolver>(*vessel_model_, model.vessel->body.sections.stations,
                                           kNoTanks, model.blocks, 0, GirderSide::kVessel);
  vessel_base_ = vessel_->displacement();
  const auto blocks = static_cast<Eigen::Index>(model.blocks.size());
  block_x_.setZero(blocks);
  block_force_.setZero(blocks);
  dock_springs_.setZero(girder_.stations().size());
  vessel_springs_.setZero(vessel_->stations().size());
  links_.reserve(model.blocks.size());
  link_block_.reserve(model.blocks.size());
  vessel_before_.setZero(2 * vessel_->stations().size());
  if (two_way_) {
    vessel_bottom_ = std::make_unique<VesselBottom>(*vessel_);
    pair_ = std::make_unique<structure::BeamPairSolver>(girder_.beam(), vessel_->beam());
    context.vessel_station_offsets = &vessel_->deflection();
    context.vessel_bottom_deflection = vessel_bottom_.get();
  }
}

Eigen::VectorXd GirderComponent::vessel_stations() const {
  return vessel_ ? Eigen::VectorXd(vessel_->stations()) : Eigen::VectorXd();
}

long GirderComponent::factorizations() const {
  return static_cast<long>(girder_.factorization_count() +
                           (pair_ ? pair_->factorization_count() : 0));
}

// The vessel girder's loads from the evaluated vessel: its slabs, its weight and inertia, and
// the blocks' forces at their contact points (`blocks`: evaluated at y).
void GirderComponent::assemble_vessel(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                                      bool blocks) {
  const FloatingBodyState& v = *c.vessel;
  const contact::DockingBlocksWorkspace* ws = blocks ? &c.blocks->contact_state() : nullptr;
  const Eigen::Matrix3d R_SW = v.R_WB.transpose();
  for (Eigen::Index i = 0; i < block_x_.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (ws != nullptr && ws->in_contact[k]) {
      block_x_(i) = (R_SW * (ws->p_WC_W[k] - v.X_WB.p_AB_A)).x();
      block_force_(i) = (R_SW * ws->f_SC_W[k]).z();
    } else {
      block_force_(i) = 0.0;
    }
  }
  GirderLoadState s;
  s.hull = &v.hull;
  s.pose = v.pose;
  s.R_WB = v.R_WB;
  s.water = &kNoWater;
  s.block_x = &block_x_;
  s.block_force = &block_force_;
  s.nu = y.segment<6>(c.layout.vessel + 7);
  s.rho = c.rho;
  s.g = c.g;
  vessel_->assemble_loads(s, !two_way_);
}

// The joint tangent: the slabs' buoyancy springs on both beams and a link per block in contact
// (its contact stiffness between its dock station and its point on the vessel); refactorised
// when the links join other nodes or elements, or a spring or a link drifted by a quarter.
void GirderComponent::update_pair_tangent(CouplingContext& c, bool blocks, bool refresh) {
  GirderLoadState d;
  d.hull = &c.dock->hull;
  d.rho = c.rho;
  d.g = c.g;
  girder_.buoyancy_springs(d, dock_springs_);
  GirderLoadState v = d;
  v.hull = &c.vessel->hull;
  vessel_->buoyancy_springs(v, vessel_springs_);
  links_.clear();
  link_block_.clear();
  if (blocks) {
    const contact::DockingBlocksWorkspace& ws = c.blocks->contact_state();
    const Eigen::VectorXi& station = girder_.block_stations();
    for (Eigen::Index i = 0; i < block_x_.size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!ws.in_contact[k] || station(i) < 0) continue;
      structure::BeamLink link;
      link.node_a = station(i);
      vessel_->locate(block_x_(i), link.element_b, link.xi_b);
      link.stiffness = ws.normal_stiffness[k];
      links_.push_back(link);
      link_block_.push_back(i);
    }
  }
  const std::vector<structure::BeamLink>& old = pair_->links();
  bool drifted = pair_->status() != structure::FactorStatus::kSuccess || old.size() != links_.size();
  for (std::size_t i = 0; i < links_.size() && !drifted; ++i) {
    drifted = old[i].node_a != links_[i].node_a || old[i].element_b != links_[i].element_b ||
              std::abs(old[i].xi_b - links_[i].xi_b) > 0.25 ||
              std::abs(old[i].stiffness - links_[i].stiffness) > 0.25 * old[i].stiffness;
  }
  auto springs_drifted = [](const Eigen::VectorXd& now, const Eigen::VectorXd& then) {
    const double floor = 1e-3 * then.mean();
    for (Eigen::Index j = 0; j < now.size(); ++j) {
      if (std::abs(now(j) - then(j)) > 0.25 * then(j) + floor) return true;
    }
    return false;
  };
  drifted = drifted || refresh || springs_drifted(dock_springs_, pair_->springs_a()) ||
            springs_drifted(vessel_springs_, pair_->springs_b());
  if (drifted) pair_->set_tangent(dock_springs_, vessel_springs_, links_);
}

// Two-way with the vessel's girder: both deflections consistent with the loads of the deflected
// bodies at y, by the modified Newton iteration on the joint tangent.
bool GirderComponent::solve_pair(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const GirderModel& m = *model_.girder;
  double previous = std::numeric_limits<double>::infinity();
  bool refresh = false;
  for (int it = 1;; ++it) {
    const bool blocks = c.blocks != nullptr && c.blocks->evaluate_contact(c, y);
    // Converged when no link's force changes by more than kLinkForceTolerance (1 N; the
    // deflection tolerance alone lets 1.5e9 N/m blocks move by 150 N each).
    assemble(c, y, blocks);
    assemble_vessel(c, y, blocks);
    update_pair_tangent(c, blocks, refresh);
    if (pair_->status() != structure::FactorStatus::kSuccess) return false;
    girder_.prepare();
    vessel_->prepare();
    pair_->solve(girder_.beam_workspace(), girder_.displacement(), vessel_->beam_workspace(),
                 vessel_->displacement());
    const double relaxation = it > 8 ? 0.5 : 1.0;
    const std::size_t links = pair_->links().size();
    link_before_.resize(static_cast<Eigen::Index>(links));  // allocates on growth only
    link_after_.resize(static_cast<Eigen::Index>(links));
    vessel_before_ = vessel_->displacement();
    pair_->link_forces(girder_.displacement(), vessel_before_, link_before_);
    const double change = std::max(girder_.complete(relaxation), vessel_->complete(relaxation));
    // The vessel bends inside its elements under the blocks' forces (deflection_at): give it
    // the forces the step predicts, F⁻¹ C Δu on top of the ones it was loaded with, so that the
    // next contact sees its own bending at the new deflection and not one iterate behind.
    if (links == links_.size()) {
      pair_->link_forces(girder_.displacement(), vessel_->displacement(), link_after_);
      for (std::size_t i = 0; i < links; ++i) {
        const Eigen::Index b = link_block_[i];
        vessel_->set_block_force(b, block_force_(b) + link_after_(static_cast<Eigen::Index>(i)) -
                                        link_before_(static_cast<Eigen::Index>(i)));
      }
    }
    girder_.iterations = it;
    vessel_->iterations = it;
    double stiffest = 0.0;
    for (const structure::BeamLink& l : links_) stiffest = std::max(stiffest, l.stiffness);
    const double tolerance =
        stiffest > 0.0 ? std::min(m.tolerance, kLinkForceTolerance / stiffest) : m.tolerance;
    if (change < tolerance) return true;
    // Not contracting (a block crossing its crushing knee, the contact set changing): the next
    // step from a tangent at the current iterate.
    refresh = change > 0.5 * previous;
    previous = change;
    if (it >= m.max_iterations || !std::isfinite(change)) return false;
    c.dock_hull->evaluate_deflected(y, girder_.deflection());
    if (!vessel_clear_of_water(c)) c.vessel_hull->evaluate_deflected(y, vessel_->deflection());
  }
}

// Whether the vessel's keel plane stays above the water at every x whatever its deflection
// (its slabs' buoyancy is then zero and need not be clipped again): the deepest mark reading
// at its ends plus its largest deflection, with 0.1 m to spare.
bool GirderComponent::vessel_clear_of_water(const CouplingContext& c) const {
  const geometry::HullSections& s = model_.vessel->body.sections;
  const double deepest = std::max(hydrostatics::draft_at(c.vessel->pose, s.x_min),
                                  hydrostatics::draft_at(c.vessel->pose, s.x_min + s.length));
  return deepest + vessel_->deflection().cwiseAbs().maxCoeff() < -0.1;
}

// The girder's loads from the evaluated dock (`blocks`: the blocks were evaluated at y).
void GirderComponent::assemble(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                               bool blocks) {
  GirderLoadState s;
  s.hull = &c.dock->hull;
  s.pose = c.dock->pose;
  s.R_WB = c.dock->R_WB;
  s.water = c.water;
  s.blocks = blocks ? &c.blocks->contact_state() : nullptr;
  if (c.rail_x != nullptr) {
    s.rail_mass_x = c.rail_x;
    s.rail_mass = c.rail_mass;
  }
  // ν for the centripetal terms; ν̇ stays 0: the rigid-body relief of the loads' imbalance
  // is the d'Alembert load of the acceleration they cause, distributed like the mass — the
  // same as −μ ν̇ plus the relief of the added-mass and damping forces — and it keeps F linear
  // in y' as IDA's iteration matrix and consistent_derivative assume.
  if (c.dock_free) s.nu = y.segment<6>(c.layout.velocity);
  s.rho = c.rho;
  s.g = c.g;
  if (two_way_ && !pair_) girder_.update_tangent(s);  // with the vessel's girder: the joint one
  girder_.assemble_loads(s, !two_way_);  // two-way: no relief (girder_coupling.hpp)
}

bool GirderComponent::solve(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const Eigen::Ref<const Eigen::VectorXd>& /*yp*/) {
  if (!two_way_) return true;
  if (pair_) return solve_pair(c, y);
  // The deflection consistent with the loads of the deflected dock at y, by modified Newton,
  // leaving the hull and the blocks evaluated at it. False when it does not converge.
  const GirderModel& m = *model_.girder;
  for (int it = 1;; ++it) {
    assemble(c, y, c.blocks != nullptr && c.blocks->evaluate_contact(c, y));
    const double change = girder_.solve(it > 8 ? 0.5 : 1.0);
    girder_.iterations = it;
    // Converged: the hull stays as evaluated at the previous iterate (within the tolerance).
    if (change < m.tolerance) return true;
    if (it >= m.max_iterations || !std::isfinite(change)) return false;
    c.dock_hull->evaluate_deflected(y, girder_.deflection());
  }
}

void GirderComponent::accept() {
  if (!two_way_) return;
  base_ = girder_.deflection();
  if (vessel_) vessel_base_ = vessel_->displacement();
}

void GirderComponent::reject() {
  if (!two_way_) return;
  girder_.set_deflection(base_);
  if (vessel_) vessel_->set_displacement(vessel_base_);
}

std::vector<double> GirderComponent::save() const {
  if (!two_way_) return {};
  std::vector<double> out(base_.data(), base_.data() + base_.size());
  const Eigen::VectorXd& w = girder_.deflection();
  const Eigen::VectorXd& k = girder_.tangent_springs();
  out.insert(out.end(), w.data(), w.data() + w.size());
  out.insert(out.end(), k.data(), k.data() + k.size());
  if (!pair_) return out;
  // The vessel's girder: its accepted and current displacements, and the joint tangent's
  // springs and links (its factor's bits shape the next solves).
  const Eigen::VectorXd& u = vessel_->displacement();
  const Eigen::VectorXd& sa = pair_->springs_a();
  const Eigen::VectorXd& sb = pair_->springs_b();
  out.insert(out.end(), vessel_base_.data(), vessel_base_.data() + vessel_base_.size());
  out.insert(out.end(), u.data(), u.data() + u.size());
  out.insert(out.end(), sa.data(), sa.data() + sa.size());
  out.insert(out.end(), sb.data(), sb.data() + sb.size());
  vessel_->append_load_values(out);  // its bending inside the elements at the next contact
  out.push_back(pair_->status() == structure::FactorStatus::kSuccess ? 1.0 : 0.0);
  out.push_back(static_cast<double>(pair_->links().size()));
  for (const structure::BeamLink& l : pair_->links()) {
    out.insert(out.end(), {static_cast<double>(l.node_a), static_cast<double>(l.element_b),
                           l.xi_b, l.stiffness});
  }
  return out;
}

void GirderComponent::restore(const std::vector<double>& values) {
  const auto nodes = static_cast<std::size_t>(base_.size());
  const std::size_t expected = two_way_ ? 3 * nodes : 0;
  if (pair_) {
    restore_pair(values, expected);
    return;
  }
  if (values.size() != expected) {
    throw InputError("saved girder: " + std::to_string(values.size()) + " values; expected " +
                     std::to_string(expected) + " (a state of the same girder and coupling)");
  }
  if (!two_way_) return;
  for (double v : values) {
    if (!std::isfinite(v)) throw InputError("saved girder: a value is not finite");
  }
  const Eigen::Map<const Eigen::VectorXd> all(values.data(), static_cast<Eigen::Index>(values.size()));
  const auto n = static_cast<Eigen::Index>(nodes);
  girder_.set_deflection(all.head(n));
  base_ = girder_.deflection();
  girder_.set_tangent_springs(all.segment(2 * n, n));
  girder_.set_deflection(all.segment(n, n));
}

void GirderComponent::restore_pair(const std::vector<double>& values, std::size_t dock_size) {
  const auto n = static_cast<std::size_t>(base_.size());
  const auto u = static_cast<std::size_t>(vessel_base_.size());
  const std::size_t loads = vessel_->load_values_size();
  const std::size_t fixed = dock_size + 2 * u + n + u / 2 + loads + 2;
  const std::size_t links =
      values.size() >= fixed ? static_cast<std::size_t>(values[fixed - 1]) : 0;
  if (values.size() < fixed || values.size() != fixed + 4 * links) {
    throw InputError("saved girder: " + std::to_string(values.size()) +
                     " values; expected a state of the same girders and coupling (the dock's " +
                     "and the vessel's, two-way)");
  }
  for (double v : values) {
    if (!std::isfinite(v)) throw InputError("saved girder: a value is not finite");
  }
  const Eigen::Map<const Eigen::VectorXd> all(values.data(), static_cast<Eigen::Index>(values.size()));
  const auto N = static_cast<Eigen::Index>(n), U = static_cast<Eigen::Index>(u);
  std::vector<structure::BeamLink> saved(links);
  Eigen::Index o = static_cast<Eigen::Index>(fixed);
  for (structure::BeamLink& l : saved) {
    l.node_a = static_cast<Eigen::Index>(all(o));
    l.element_b = static_cast<Eigen::Index>(all(o + 1));
    l.xi_b = all(o + 2);
    l.stiffness = all(o + 3);
    o += 4;
  }
  girder_.set_deflection(all.head(N));
  base_ = girder_.deflection();
  girder_.set_tangent_springs(all.segment(2 * N, N));
  girder_.set_deflection(all.segment(N, N));
  Eigen::Index v = 3 * N;
  vessel_->set_load_values(values.data() + (v + 2 * U + N + U / 2));
  vessel_->set_displacement(all.segment(v, U));
  vessel_base_ = vessel_->displacement();
  if (all(static_cast<Eigen::Index>(fixed) - 2) > 0.5) {
    pair_->set_tangent(all.segment(v + 2 * U, N), all.segment(v + 2 * U + N, U / 2), saved);
  }
  vessel_->set_displacement(all.segment(v + U, U));
}

void GirderComponent::declare_outputs(OutputCatalog& catalog) {
  const int n = static_cast<int>(stations().size());
  out_first_ = catalog.vector("deflection", "station", n, "m",
                              "deflection of the dock girder relative to the chord through its "
                              "ends",
                              "positive up (hogging: the middle above the chord)");
  catalog.vector("shear_force", "station", n, "N",
                 "shear force of the dock girder: the net upward load aft of the cut");
  catalog.vector("bending_moment", "station", n, "N m", "bending moment of the dock girder",
                 "sagging positive");
  catalog.vector("stress_deck", "station", n, "Pa",
                 "longitudinal bending stress at the top deck", "tension positive");
  catalog.vector("stress_bottom", "station", n, "Pa", "longitudinal bending stress at the bottom",
                 "tension positive");
  // What a deflection-monitoring system reads: the deflection amidships (chord reference).
  const Eigen::VectorXd& x = stations();
  const double middle = 0.5 * (x[0] + x[x.size() - 1]);
  for (Eigen::Index i = 1; i < x.size(); ++i) {
    if (std::abs(x[i] - middle) < std::abs(x[monitored_] - middle)) monitored_ = i;
  }
  char name[160];
  std::snprintf(name, sizeof name, "girder deflection at x = %g m relative to the chord",
                x[monitored_]);
  catalog.scalar("monitored_deflection", "m", name,
                 "a deflection-monitoring system's reading; positive hogging");
  catalog.scalar("girder_load_imbalance", "1",
                 "loads not in equilibrium on the girder (added mass, damping, mooring) as the "
                 "largest chord reaction over the total load");
  catalog.scalar("girder_iterations", "1",
                 "iterations of the two-way girder coupling's last solve");
  if (!vessel_) return;
  const int m = static_cast<int>(vessel_->stations().size());
  vessel_out_first_ = catalog.vector(
      "vessel_deflection", "vessel_station", m, "m",
      "deflection of the vessel's hull girder relative to the chord through its ends",
      "positive up (hogging: the middle above the chord)");
  catalog.vector("vessel_shear_force", "vessel_station", m, "N",
                 "shear force of the vessel's hull girder: the net upward load aft of the cut");
  catalog.vector("vessel_bending_moment", "vessel_station", m, "N m",
                 "bending moment of the vessel's hull girder", "sagging positive");
}

void GirderComponent::outputs(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                              const Eigen::Ref<const Eigen::VectorXd>& /*yp*/, OutputFrame& frame) {
  // One-way: the beam under the rigid loads; two-way: the converged solve of the residual.
  if (!two_way_) {
    assemble(c, y, c.blocks != nullptr && c.blocks->evaluate_contact(c, y));
    girder_.solve();
  }
  girder_.outputs(out_);
  const auto n = static_cast<Eigen::Index>(stations().size());
  int o = out_first_;
  for (const Eigen::VectorXd* v : {&out_.deflection, &out_.shear_force, &out_.bending_moment,
                                   &out_.stress_deck, &out_.stress_bottom}) {
    frame.segment(o, n) = *v;
    o += static_cast<int>(n);
  }
  frame[o] = out_.deflection[monitored_];
  frame[o + 1] = out_.load_imbalance;
  frame[o + 2] = static_cast<double>(out_.iterations);
  if (!vessel_) return;
  if (!two_way_) {
    assemble_vessel(c, y, c.blocks != nullptr && c.blocks->evaluate_contact(c, y));
    vessel_->solve();
  }
  vessel_->outputs(vessel_out_);
  const auto m = static_cast<Eigen::Index>(vessel_->stations().size());
  o = vessel_out_first_;
  for (const Eigen::VectorXd* v :
       {&vessel_out_.deflection, &vessel_out_.shear_force, &vessel_out_.bending_moment}) {
    frame.segment(o, m) = *v;
    o += static_cast<int>(m);
  }
}

}  // namespace floatdock::simulation
