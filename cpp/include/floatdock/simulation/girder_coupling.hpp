#pragma once
/// @file girder_coupling.hpp
/// The dock girder inside the coupled simulation (docs/physics.md §9; docs/architecture.md, "Structure
/// coupling"): the loads of the dynamic analysis on the Timoshenko beam of
/// structure/beam_model.hpp, with nodes at the dock's slab stations, and the two-way feedback
/// of its deflection into the slabs' buoyancy and the block tops.
///
/// Loads along the body x axis, body-z components (N, + up; the girder bends in the dock's
/// own vertical plane), at the current pose, velocities and accelerations:
///   buoyancy        ρ g V_k R_zz per slab with its centre of buoyancy (a uniform and a linear
///                   part per element, so that the resultant and its line of action are
///                   exact: the shear force and bending moment at every station are exact);
///   lightship       μ_e (−g R_zz − a_z(x_e)) per element: the distributed lightship, its weight
///                   and its centripetal inertia; the lightship point masses and the
///                   rail cranes (at their current x) likewise;
///   tank water      each tank's weight and inertia spread over its length with a linear
///                   density that has the water's mass and x-centroid (a triangle when the
///                   centroid is within a sixth of the length from an end, so that it stays
///                   ≥ 0), split over the elements it covers (resultant and centroid each);
///   blocks          the block reactions on the dock (contact::block_beam_point_loads).
/// Here R_zz = cos φ cos θ (body z of the vertical), and a_z(x) the body-z acceleration of the
/// point (x, 0, 0) from ν̇ (given) and the velocity terms (ω × v)_z + (ω × (ω × r))_z.
/// The d'Alembert inertia: whatever the loads above leave unbalanced (the rigid body's
/// acceleration, and the hydrodynamic added-mass and damping forces and the mooring, which are
/// not distributed) is balanced by the load of a rigid-body acceleration a_G + α (x − x_G)
/// distributed like the dock's mass (lightship and water: inertia relief), so that the girder
/// is in exact equilibrium. The coupled system passes ν̇ = 0: the relief then gives the same
/// loads as −μ ν̇ plus a relief of the undistributed forces, and the residual stays linear in
/// y'. The relieved share is reported (GirderOutputs::load_imbalance). One-way coupling
/// relieves; two-way coupling does not, inside its iteration: a relief that follows the block
/// loads couples every station to every block (a non-symmetric, dense tangent), and one frozen
/// at the iteration's start makes the residual depend on the warm start, which stalls IDA. Its
/// chord reactions carry the imbalance instead — the dock's own acceleration and the
/// undistributed forces, a few 1e-4 of the loads once the vessel has settled (reported) — a
/// known difference between the two modes.
///
/// The beam is free–free; its deflection is taken relative to the chord through its ends
/// (BeamSupport::kChord), as a deflection-monitoring system reads it.
///
/// Coupling modes: kNone (no girder), kOneWay (the deflection and section forces from the
/// rigid loads, computed at each output only: the dynamics never see them), kTwoWay (inside
/// every residual evaluation the deflection w moves the slabs (hydrostatics::evaluate_hull's
/// station offsets) and the block tops (contact::evaluate_docking_blocks' top offsets), and
/// the loads are those of the deflected dock). Two-way solves the fixed point
/// K w = f(w) by modified Newton: (K + S) w_{k+1} = f(w_k) + S w_k, with S the node springs of
/// the blocks' contact stiffness and the slabs' buoyancy stiffness ρ g A_wp (lumped at the
/// nodes), refactorised (numerically only) when S drifts by more than a quarter; warm-started
/// from the last solution, it stops when the deflection changes by less than `tolerance`.
/// Where a slab's deck crosses the waterline its buoyancy has a kink and the iterates may
/// alternate: after 8 iterations the steps are halved (under-relaxation).
/// The blocks' damping sees the rigid top velocity (the deflection rate is not a state).
/// The tanks stay rigid with the body (their bottoms do not follow the deflection).

#include <Eigen/Core>
#include <vector>

#include "floatdock/structure/beam_model.hpp"
#include "floatdock/structure/section_properties.hpp"

namespace floatdock::simulation {

/// How the girder takes part in the simulation (see the file comment).
enum class GirderCoupling { kNone, kOneWay, kTwoWay };

/// Which body a girder belongs to: the dock (blocks at its stations, tanks, cranes) or the
/// vessel (the blocks' contact points move along it).
enum class GirderSide { kDock, kVessel };

/// Name of a mode: "none", "one_way", "two_way".
const char* to_string(GirderCoupling coupling);
/// Parses a mode name; InputError naming `field` otherwise.
GirderCoupling girder_coupling_from_string(const std::string& field, const std::string& text);

/// The girder of a dock: section, lightship distribution and coupling. Plain data, checked by
/// validate_coupled_model. Its beam's nodes are the dock's slab stations.
struct GirderModel {
  GirderCoupling coupling = GirderCoupling::kOneWay;  ///< none, one-way or two-way
  /// One section (uniform girder) or one per element (slab).
  std::vector<structure::SectionProperties> sections;
  structure::BeamTheory theory = structure::BeamTheory::kTimoshenko;  ///< element theory
  /// The distributed lightship per slab (kg/m, ≥ 0), one per element; with the point masses
  /// it must add up to the dock's lightship mass.
  Eigen::VectorXd lightship_mass_per_length;
  /// Lightship point masses (cranes, …): body x (m) and mass (kg), within the stations.
  Eigen::VectorXd point_mass_x, point_mass;
  /// Two-way: the iteration stops when max |Δw| < tolerance (m, > 0).
  double tolerance = 1e-7;
  /// Two-way: the most iterations per evaluation (≥ 1); more is a failed evaluation.
  int max_iterations = 60;
};

/// Everything the girder reports at one output (SI; per station unless said).
struct GirderOutputs {
  Eigen::VectorXd deflection;      ///< relative to the chord through the ends (m, + up)
  Eigen::VectorXd shear_force;     ///< V (N), load aft of the cut
  Eigen::VectorXd bending_moment;  ///< M (N·m, sagging positive)
  Eigen::VectorXd stress_deck;     ///< σ at the deck (Pa, tension positive)
  Eigen::VectorXd stress_bottom;   ///< σ at the bottom (Pa, tension positive)
  double load_imbalance = 0.0;     ///< |net force| / Σ |loads| balanced by the relief (1);
                                   ///< Σ |loads|: weights, buoyancy, blocks, point masses
  int iterations = 0;              ///< two-way: iterations of the last solve
};

}  // namespace floatdock::simulation

#include <optional>

#include "floatdock/contact/docking_blocks.hpp"
#include "floatdock/dynamics/rigid_body.hpp"
#include "floatdock/hydrostatics/floating_pose.hpp"
#include "floatdock/hydrostatics/hull_hydrostatics.hpp"
#include "floatdock/hydrostatics/tank.hpp"

namespace floatdock::simulation {

/// The evaluated dock the girder loads come from (references into the coupled workspace).
struct GirderLoadState {
  const hydrostatics::HullWorkspace* hull = nullptr;         ///< the clipped slabs
  hydrostatics::FloatingPose pose;                            ///< the dock's floating pose
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();         ///< dock → earth
  const std::vector<hydrostatics::TankState>* water = nullptr;  ///< the tanks' water
  const contact::DockingBlocksWorkspace* blocks = nullptr;    ///< null: no blocks in contact
  /// The vessel's girder: the body x (m) of each block's contact point and the block's force
  /// on the vessel along its body z (N, + up), one per block (null: no blocks in contact).
  const Eigen::VectorXd* block_x = nullptr;
  const Eigen::VectorXd* block_force = nullptr;  ///< see block_x
  /// The rail cranes now (CoupledModel::cranes): body x (m) and mass (kg) of each, or null
  /// without cranes. Loaded like the lightship's point masses, at their current x.
  const Eigen::VectorXd* rail_mass_x = nullptr;
  const Eigen::VectorXd* rail_mass = nullptr;  ///< see rail_mass_x
  dynamics::Vector6d nu = dynamics::Vector6d::Zero();         ///< ν of the dock
  dynamics::Vector6d nu_dot = dynamics::Vector6d::Zero();     ///< ν̇ of the dock
  double rho = 1025.0, g = 9.80665;                           ///< environment
};

/// The girder's beam, loads and two-way iteration state for one dock (a workspace of the
/// coupled system; sized once, then allocation-free except when the tangent is refactorised).
class GirderSolver {
 public:
  /// Builds the beam (nodes at `stations`), validates the model against the dock's tanks and
  /// blocks (InputError naming the field): sections, lightship per element, point masses
  /// within the stations, and — for two-way coupling — every block at a station.
  /// `rail_masses`: the number of rail cranes (their point loads follow GirderLoadState).
  /// `side`: the vessel's girder takes its block loads from GirderLoadState::block_x and
  /// block_force, and its blocks need not be at stations.
  GirderSolver(const GirderModel& model, const std::vector<double>& stations,
               const hydrostatics::TankSet& tanks, const contact::DockingBlocks& blocks,
               Eigen::Index rail_masses = 0, GirderSide side = GirderSide::kDock);

  /// The loads at `state` (its hull evaluated at the current deflection); `relieve`: balance
  /// what they leave unbalanced by the rigid-body relief (see the file comment), else the
  /// chord reactions carry it.
  void assemble_loads(const GirderLoadState& state, bool relieve);
  /// Two-way: the springs S from the blocks' contact stiffness and the slabs' waterplane at
  /// `state`; refactorises when they drifted by more than a quarter from the factorised ones.
  void update_tangent(const GirderLoadState& state);
  /// Solves for the assembled loads: (K + S) w' = f + S w, then w ← w + r (w' − w) with the
  /// relaxation r ∈ (0, 1] (two-way). Returns max |w' − w| (m).
  double solve(double relaxation = 1.0);
  /// The two halves of solve() around a joint solve of this beam with another
  /// (structure::BeamPairSolver): prepare() forms the load vector of the assembled loads;
  /// complete() takes the joint solution from the workspace and updates the deflection as
  /// solve() does. Returns max |w' − w| (m).
  void prepare() { solver_.prepare(loads_, workspace_); }
  double complete(double relaxation = 1.0);
  /// The slabs' buoyancy stiffness ρ g A_wp lumped at the nodes (N/m) at `state`, into `out`.
  void buoyancy_springs(const GirderLoadState& state, Eigen::Ref<Eigen::VectorXd> out) const;
  /// The beam's current deflection at body x (m): its nodal deflections and rotations through
  /// the element's shape functions plus the element's own bending under its loads of the last
  /// assembly (structure::ClampedElementDeflection); x is clamped to the stations.
  double deflection_at(double x) const;
  /// The element holding body x and the position ξ ∈ [0, 1] in it (x clamped to the stations).
  void locate(double x, Eigen::Index& element, double& xi) const;
  /// The current displacements (w, θ per node; m, rad): the iteration's state.
  const Eigen::VectorXd& displacement() const { return displacement_; }
  /// Sets the displacements (a saved state or a warm start; updates deflection()).
  void set_displacement(const Eigen::Ref<const Eigen::VectorXd>& u);
  /// The vessel's girder: replaces block i's force in the assembled loads (N, + up), e.g. by
  /// the force a joint step predicts, for the element's own bending in deflection_at().
  void set_block_force(Eigen::Index i, double force) {
    loads_.point_forces(slab_points_ + mass_points_ + i) = force;
  }
  /// The assembled loads as values (what deflection_at() reads until the next assembly: part
  /// of a saved state), appended to `out`; load_values_size() of them.
  void append_load_values(std::vector<double>& out) const;
  std::size_t load_values_size() const;
  /// Restores append_load_values' values (load_values_size() of them from `values`).
  void set_load_values(const double* values);
  /// Per block: its station (dock girder, two-way), else −1.
  const Eigen::VectorXi& block_stations() const { return block_station_; }
  /// The beam and its workspace (for a joint solve).
  const structure::BeamSolver& beam() const { return solver_; }
  structure::BeamWorkspace& beam_workspace() { return workspace_; }
  /// The current deflection per station (m, the slabs' offsets; zero until a two-way solve).
  const Eigen::VectorXd& deflection() const { return deflection_; }
  /// Sets the deflection (a saved state or the Jacobian's base point); no solve.
  void set_deflection(const Eigen::Ref<const Eigen::VectorXd>& w);
  /// The current deflection at each block (m; the block tops' offsets).
  const Eigen::VectorXd& block_offsets() const { return block_offsets_; }
  /// Copies the last solve's results (allocates `out` on first use only).
  void outputs(GirderOutputs& out) const;
  /// The beam's stations (m).
  const Eigen::VectorXd& stations() const { return solver_.model().stations(); }
  /// Two-way: the springs of the factorised tangent (zero until update_tangent first
  /// refactorised): with the deflection, the state of the modified Newton iteration.
  const Eigen::VectorXd& tangent_springs() const { return factored_springs_; }
  /// Restores tangent_springs() (refactorises unless they are all zero, i.e. never set).
  void set_tangent_springs(const Eigen::Ref<const Eigen::VectorXd>& springs);
  /// Number of numeric factorisations so far.
  std::int64_t factorization_count() const { return solver_.factorization_count(); }
  int iterations = 0;  ///< iterations of the last two-way evaluation (set by the caller)

 private:
  const GirderModel* model_;
  const hydrostatics::TankSet* tanks_;
  structure::BeamSolver solver_;
  structure::BeamWorkspace workspace_;
  structure::BeamLoads loads_;
  Eigen::VectorXd element_mass_;    // kg per element: lightship + tank water
  Eigen::VectorXd element_moment_;  // kg·m: its first moment about the element's middle
  Eigen::VectorXd tank_x0_, tank_x1_;  // each tank's x extent (m)
  Eigen::VectorXd point_x_, point_m_;  // the point masses: the model's, then the rail cranes
  Eigen::Index rail_masses_ = 0;
  Eigen::VectorXi block_station_;  // per block: its station (two-way), else −1
  GirderSide side_ = GirderSide::kDock;
  Eigen::VectorXd deflection_, block_offsets_, springs_, factored_springs_, relaxed_;
  Eigen::VectorXd displacement_;  // w, θ per node: deflection_ with the rotations
  double take_solution(double relaxation);
  Eigen::Index slab_points_ = 0, mass_points_ = 0, block_points_ = 0;  // point-load blocks
  double load_imbalance_ = 0.0;  // |net force| / Σ |loads| before the relief
  double load_scale_ = 0.0;      // Σ |weights and inertia| + Σ |buoyancy| per element
  double relief_a_ = 0.0, relief_alpha_ = 0.0;  // the relief's a_G (m/s²) and α (rad/s²)
  void relieve_imbalance(bool apply);
  void apply_relief(double x_g);
};

}  // namespace floatdock::simulation
