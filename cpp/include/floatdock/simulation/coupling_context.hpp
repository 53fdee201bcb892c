#pragma once
/// @file coupling_context.hpp
/// What the components of the coupled DAE publish to each other during one evaluation
/// (docs/architecture.md, "Coupling components"): the layout of y, the bodies' evaluated
/// states, the tanks' water, the network's commands and flows, the girder's deflection, the
/// rail cranes' positions, and the loads gathered on each body before their rows are formed.
/// A component writes only the quantities it owns (named with it below) and reads the others;
/// a quantity whose owner is absent keeps its neutral value (no offsets, no loads, no water).

#include <Eigen/Core>
#include <vector>

#include "floatdock/contact/docking_blocks.hpp"
#include "floatdock/core/wrench.hpp"
#include "floatdock/hydraulics/pipe_network.hpp"
#include "floatdock/simulation/coupled_model.hpp"
#include "floatdock/simulation/floating_body.hpp"

namespace floatdock::simulation {

struct CouplingContext;

/// Offsets of the blocks of y (each component's rows, in assembly order).
struct CoupledLayout {
  int position = 0;      ///< the dock's p_WDo_W, 3
  int quaternion = 3;    ///< its q_WD, 4 (w, x, y, z)
  int velocity = 7;      ///< its ν, 6
  int bodies = 1;        ///< 1 (the dock) or 2 (dock and vessel)
  int vessel = -1;       ///< the vessel's block (13: p, q, ν as the dock's), −1 without one
  int tanks = 13;        ///< V, one per tank (after the bodies: 13 × bodies)
  int valves = 0;        ///< θ, one per valve
  int sea = 0;           ///< W_sea, 1
  int size = 0;          ///< total n
  int tank_count = 0, valve_count = 0;  ///< block sizes
  int network_size = 0;  ///< size of the network's solution x = [Q; h] (not in y)
  int cranes = 0;        ///< per rail crane s, u (2 each, after the sea component)
  int crane_count = 0;   ///< number of rail cranes
};

/// The docking blocks as other components use them (the girder's iteration, the stop
/// conditions): owned by the blocks component.
class BlockContact {
 public:
  virtual ~BlockContact() = default;
  /// Evaluates the blocks at the poses and velocities of y with the girder's current block
  /// offsets; false without blocks.
  virtual bool evaluate_contact(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) = 0;
  /// The state of the blocks at the last evaluate_contact.
  virtual const contact::DockingBlocksWorkspace& contact_state() const = 0;
  /// The blocks' vertical support of the vessel over its weight at y (evaluates; 0 without
  /// blocks).
  virtual double load_fraction(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) = 0;
};

/// The dock's hull as the two-way girder re-evaluates it at a deflection: owned by the dock.
class DeflectableHull {
 public:
  virtual ~DeflectableHull() = default;
  /// Re-evaluates the dock's hull at the pose of y with its stations moved by `offsets` (m).
  virtual void evaluate_deflected(const Eigen::Ref<const Eigen::VectorXd>& y,
                                  const Eigen::Ref<const Eigen::VectorXd>& offsets) = 0;
};

/// See the file comment. Sized once at assembly; nothing in it allocates at run time.
struct CouplingContext {
  const CoupledModel* model = nullptr;  ///< the system's model
  double rho = 1025.0, g = 9.80665;     ///< environment
  CoupledLayout layout;                 ///< the system's (set at assembly)
  bool dock_free = true;                ///< the dock moves (BodyMotion::kFree)

  // The bodies (their components: "dock", "vessel"), evaluated at y.
  FloatingBodyState* dock = nullptr;    ///< never null after assembly
  FloatingBodyState* vessel = nullptr;  ///< null without a vessel
  DeflectableHull* dock_hull = nullptr;

  // The girder ("girder"): station and block offsets of the deflected dock (two-way); empty.
  const Eigen::VectorXd* station_offsets = nullptr;
  const Eigen::VectorXd* block_offsets = nullptr;

  // The tanks ("tanks"): their water at y, and their gates (1: may give / take water).
  const std::vector<hydrostatics::TankState>* water = nullptr;
  const std::vector<char>* tank_gives = nullptr;
  const std::vector<char>* tank_takes = nullptr;

  // The network ("network"): its commands and malfunctions, the inputs it was last solved
  // with (valve openings as the actuators are, boundary heads), and the flows of its last
  // solve into each tank and into the sea (m³/s).
  const hydraulics::NetworkInputs* commands = nullptr;
  const hydraulics::NetworkInputs* network_inputs = nullptr;
  Eigen::VectorXd tank_inflow;
  double sea_inflow = 0.0;

  // The rail cranes ("cranes"): body x of each crane's centre of gravity and its mass (null
  // without cranes); whether their u̇ couples into the dock's inertia (then they, not the
  // dock, solve the dock's ν̇ for a consistent y').
  const Eigen::VectorXd* rail_x = nullptr;
  const Eigen::VectorXd* rail_mass = nullptr;
  bool rail_couples_dock_inertia = false;

  // The docking blocks ("blocks"): null without a vessel.
  BlockContact* blocks = nullptr;

  // The loads stage: external wrenches and moving masses on each body (reset before it).
  FloatingBodyLoads dock_loads, vessel_loads;

  /// Adds a wrench given about a body's origin in earth axes to that body's loads (in its body
  /// axes, as the rows take them).
  static void add(FloatingBodyLoads& loads, const FloatingBodyState& body, const core::Wrench& F_W) {
    loads.tau_B.head<3>() += body.R_WB.transpose() * F_W.force;
    loads.tau_B.tail<3>() += body.R_WB.transpose() * F_W.torque;
  }
  void add_to_dock(const core::Wrench& F_W) { add(dock_loads, *dock, F_W); }  ///< see add
  void add_to_vessel(const core::Wrench& F_W) { add(vessel_loads, *vessel, F_W); }  ///< see add

  /// Resets the loads before the loads stage (the dock keeps its water and hold flag).
  void begin_loads() {
    dock_loads.tau_B.setZero();
    dock_loads.horizontal_stiffness.setZero();
    dock_loads.rail_masses = nullptr;
    vessel_loads.tau_B.setZero();
    vessel_loads.horizontal_stiffness.setZero();
  }
};

}  // namespace floatdock::simulation
