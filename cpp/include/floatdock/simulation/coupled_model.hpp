#pragma once
/// @file coupled_model.hpp
/// The immutable model of the coupled time-domain simulation (docs/architecture.md, "The coupled
/// DAE"): a floating dock as a 6-DOF rigid body with its sectioned hull, its ballast tanks, its
/// ballast pipe network, its mooring lines and its hydrodynamic coefficients. Built once from
/// validated input (python/floatdock/simulation.py assembles it from the model files) and
/// shared, read-only, by the DAE (`CoupledSystem`) and the running `Simulation`.
///
/// Frames (docs/conventions.md, docs/notation.md): the dock body frame D (origin at the aft end, on
/// the centreline, on the keel; x fwd, y port, z up) and the earth frame W (z up, calm water at
/// z = 0).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "floatdock/contact/docking_blocks.hpp"
#include "floatdock/core/environment.hpp"
#include "floatdock/cranes/rail_crane.hpp"
#include "floatdock/hydraulics/pipe_network.hpp"
#include "floatdock/hydrostatics/dock_criteria.hpp"
#include "floatdock/hydrostatics/tank.hpp"
#include "floatdock/geometry/height_map.hpp"
#include "floatdock/mooring/dock_vessel_links.hpp"
#include "floatdock/mooring/mooring_line_set.hpp"
#include "floatdock/simulation/floating_body.hpp"
#include "floatdock/simulation/girder_coupling.hpp"

namespace floatdock::simulation {

/// Whether the dock moves (6-DOF dynamics) or is held at its initial pose (a fixed dock: the
/// gravity-flooding check of docs/physics.md §6, or a dock on a grid).
enum class BodyMotion { kFree, kFixed };

/// What a boundary node of the network is bound to.
enum class BoundaryKind {
  kTank,  ///< a tank connection: head = the tank's free-surface level in W (vented tank)
  kSea,   ///< a sea chest or a hole's outside: head = max(z_W, 0), gives water when submerged
  kOutlet,  ///< an overboard discharge: head = max(z_W, 0) (atmospheric above the water)
};

/// Binding of one boundary node of the network to the dock.
struct BoundaryBinding {
  BoundaryKind kind = BoundaryKind::kSea;  ///< what it is
  int tank = -1;                           ///< kTank: index in the dock's TankSet
  Eigen::Vector3d p_DN_D = Eigen::Vector3d::Zero();  ///< kSea, kOutlet: node position, D (m)
};

/// The docked vessel: a floating body and its hull-bottom height map (body frame, for the
/// docking blocks).
struct VesselModel {
  FloatingBodyModel body;                  ///< mass, hull slabs, hydrodynamics, damping
  std::optional<geometry::HeightMap> bottom;  ///< z_bottom(x, y) of the hull (body frame, m)
  /// The vessel's hull girder (docs/physics.md §9): its sections and mass per length on the
  /// elements between its slab stations (the distribution must add up to its mass; no point
  /// masses, tanks or cranes). It takes the dock girder's coupling: one-way, it is solved under
  /// the rigid vessel's loads at the outputs; two-way, both girders are solved together through
  /// the blocks. None: a rigid vessel.
  std::optional<GirderModel> girder;
};

/// The rail cranes (their model and travel: floatdock/cranes/rail_crane.hpp).
using cranes::RailCrane;

/// When the vessel counts as slid off the docking blocks (docs/physics.md §4), checked by the
/// engine at every output time: the blocks carry at least `resting_fraction` of its weight, its
/// keel at its LCG (vessel frame (lcg, 0, 0)) is more than `limit` sideways from the dock's
/// centreline (the keel-block row) and it is sliding: the largest slip speed on the blocks
/// exceeds `sliding_speed`, beyond the creep of the blocks' regularised friction. The run then
/// ends with the status "vessel_slid_off_blocks" at that output time.
struct SlideOffCheck {
  double lcg = 0.0;               ///< vessel body x of its centre of gravity (m)
  double limit = 0.0;             ///< sideways offset of the keel off the blocks (m, > 0)
  double resting_fraction = 0.5;  ///< the blocks' least share of the weight (0, 1]
  double sliding_speed = 0.01;    ///< slip speed above which it slides (m/s, > 0)
};

/// The dock of the coupled simulation. Plain data; `validate_coupled_model` checks it and the
/// `CoupledSystem` constructor calls that.
struct CoupledModel {
  core::Environment environment;  ///< ρ, g, water depth
  BodyMotion motion = BodyMotion::kFree;  ///< free or held

  /// The dock as a floating body: its lightship (structure, outfit and fixed point masses such
  /// as cranes, without ballast water), hull slabs, added mass / damping table and damping
  /// ratios. The tank water is added at every evaluation as point masses at the water
  /// centroids (docs/physics.md §5: its weight acts at the clipped centroid, its mass is added to
  /// M_RB; its own rotational inertia about the centroid is neglected, the free surface stays
  /// level).
  FloatingBodyModel dock;
  hydrostatics::DockDecks decks;     ///< decks: freeboards, sinking (top deck awash)
  hydrostatics::TankSet tanks;       ///< ballast tanks, in result order
  hydraulics::PipeNetwork network;   ///< the ballast network
  /// Per boundary node of `network` (in `network.boundary_nodes` order): its binding.
  std::vector<BoundaryBinding> boundaries;
  /// Per valve of `network`: actuator speed (rad/s, > 0); REFERENCE_DOCK: 90° in 30 s.
  std::vector<double> valve_rate;
  /// Dock mooring lines (may hold no line).
  mooring::MooringLineSet mooring;
  /// The docked vessel, when the scenario has one: a second floating body, tied to the dock by
  /// ropes and fenders (`vessel_links`).
  std::optional<VesselModel> vessel;
  /// Ropes and fenders between the dock and the vessel (none without a vessel).
  mooring::DockVesselLinks vessel_links;
  /// The docking blocks on the pontoon deck (docs/physics.md §4); they act between the dock and
  /// the vessel's hull bottom (VesselModel::bottom) when there is a vessel.
  contact::DockingBlocks blocks;
  /// Cranes on rails along the dock (RailCrane); their masses are not in `dock.mass` (nor in
  /// the girder's point masses): they are added at their current positions at every
  /// evaluation.
  std::vector<RailCrane> cranes;
  /// The dock girder (docs/physics.md §9): none, or its section, lightship distribution and the
  /// coupling mode (girder_coupling.hpp). Its beam's nodes are the dock's slab stations.
  std::optional<GirderModel> girder;
  /// The slide-off check of a vessel on blocks (none: not checked).
  std::optional<SlideOffCheck> slide_off;
  /// The tank's "empty" and "full" margins as a fraction of its capacity: outflow stops when
  /// the water falls to ε = fraction × capacity (the suction bell) and inflow stops when it
  /// rises to capacity − ε (the vent); each restarts once the volume has moved a further ε
  /// away (hysteresis). The stops are exact events (IDA roots) that switch the tank's
  /// network gate, so V stays in [0, capacity] (docs/physics.md §6). Default 1e-3.
  double tank_cutoff_fraction = 1e-3;
  /// Band (m) over which a sea chest stops giving water as it emerges. Default 0.05 m.
  double sea_chest_band = 0.05;
  /// Angle band (rad) within which a valve actuator slows before reaching its command; outside
  /// it the actuator runs at full speed. Default 1° (a motorised valve's limit switch).
  double valve_band = 0.017453292519943295;
  /// Seal angle θ_s (rad) of the valves: the disc passes no water (only the network's leak
  /// conductance) until the actuator is θ_s open, and the table's openings are reached at
  /// θ_s + θ (π/2 − θ_s)/(π/2). A butterfly valve seals on its seat over the first degree or
  /// so; numerically this keeps a closed valve's conductance independent of the actuator's
  /// integration noise (of the order of its absolute tolerance), which would otherwise swamp
  /// the leak conductance and leave the heads of closed-off sections undetermined.
  /// Default 0.5°.
  double valve_seal_angle = 0.008726646259971648;
};

/// Throws InputError naming the field, the value and what was expected unless the model is
/// consistent: valid environment and lightship, at least one slab, decks ordered, one binding
/// per boundary node with tank indices in range and tank nodes bound to tanks, one positive
/// valve rate per valve, damping ratios in [0, 2], positive bands; a girder's lightship
/// distribution and point masses adding up to the dock's lightship mass (to 1e-6); rail cranes
/// with unique names, positive mass, speed, acceleration and buffer period, x_min < x_max with
/// the start x between them, rolling resistance in [0, 0.5].
void validate_coupled_model(const CoupledModel& model);

}  // namespace floatdock::simulation
