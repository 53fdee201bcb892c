#pragma once
/// @file coupled_system.hpp
/// The coupled DAE F(t, y, y') = 0 of a floating dock (ARCHITECTURE.md, "The coupled DAE"):
/// 6-DOF rigid-body motion loaded by exact hydrostatics, tank water, mooring, added mass and
/// damping (PHYSICS.md §1, §2, §3, §5), tank volumes filled and drained by the quasi-static
/// ballast network (§6), and valve actuators moving at a finite rate.
///
/// State vector y (layout `CoupledLayout`, all SI):
///   [p_WDo_W (3, m); q_WD (4: w, x, y, z); ν = (v_WDo_D, w_WD_D) (6, m/s, rad/s);
///    V (one per tank, m³); θ (one per valve, rad); W_sea (1, m³: water taken in from the sea,
///    net, since the start — a quadrature for the conservation check); per rail crane its
///    position s (body x of its centre of gravity, m) and speed u = ṡ along the rail (m/s)].
/// Rows, in the same order:
///   kinematics  ṗ − R_WD v = 0,  q̇ − T(q) w = 0                       (Fossen 2011, eq. 2.88)
///   dynamics    (M(V) + A(T)) ν̇ + C(ν) ν + B ν − τ_g − τ_hs − τ_moor = 0   (PHYSICS.md §5)
///   tanks       V̇_j − Σ Q into tank j = 0
///   valves      θ̇ − r sat((θ_cmd − θ)/δ_θ) = 0   (rate-limited actuator, band δ_θ)
///   sea         Ẇ_sea − Σ Q out of the sea nodes = 0
///   cranes      ṡ − u = 0 and, by mode (CraneMode):
///               braked  u̇ + a sat(u/δ_u) = 0                    (brakes: stop at a, hold)
///               driven  u̇ − a sat((v_d(s) − u)/δ_u) = 0,  v_d = v sat((x_cmd − s)/d),
///                       d = v²/a (travel at v, slowing at ≤ a into the target and holding)
///               free    u̇ + eₓ·(v̇ + ω̇ × c) − a_d − f = 0, with the driving acceleration
///                       a_d = g eₓ·ĝ_D − eₓ·(ω × v + ω × (ω × c)) + buffers and the rolling
///                       resistance f = −clamp(a_d + u/τ_s, ±μ_r g_n) (g_n: gravity normal
///                       to the rail): Coulomb's law, regularised so that a crane whose a_d is
///                       below μ_r g_n comes to rest exactly (u = 0 is an equilibrium) instead
///                       of creeping. End buffers: a spring–damper of the crane's
///                       buffer_period and damping ratio beyond x_min / x_max.
///               The crane is a point mass in the dock's M at c = (s, y_c, z_c) with its
///               weight there, and the dock's rows get m (u̇ eₓ + 2 ω × u eₓ) at c (the
///               crane's acceleration relative to the dock): the rail carries m (g − a_C).
/// For a held dock (BodyMotion::kFixed) the dynamics rows are ν̇ = 0 (ν stays 0).
///
/// The ballast network is quasi-static (PHYSICS.md §6: steady flow at each instant). Its
/// unknowns x = [Q (per link); h (per junction)] are not IDA variables: every residual
/// evaluation solves the network rows (hydraulics::network_residual) for the boundary heads of
/// the current tank levels and pose by the steady solver (hydraulics::SteadySolver: Newton
/// with line search), warm-started from the last accepted solution. The flows are then
/// functions of the differential state and the DAE is an implicit ODE. Why not algebraic rows
/// in IDA, as ARCHITECTURE.md first sketched: IDA's Newton has no line search, and the
/// network's one-sided laws (check valves, empty/full gates) next to sections that closed
/// valves join only through leak conductances made it diverge (tested on FD150: failures at
/// valve cracking and at tanks emptying, with dense or KLU and with difference-quotient
/// Jacobians alike); the line-searched steady solve converges from the previous solution in
/// one to three iterations.
///
/// Conventions of the loads: τ are wrenches about the dock origin in body axes (N, N·m).
/// τ_hs: buoyancy ρ g ∇ e_z(W) at the centre of buoyancy from the exact clipping of the slabs
/// (hydrostatics::evaluate_hull); τ_g: the lightship's weight and each tank's water weight at
/// its clipped centroid (free surfaces act through it, PHYSICS.md §1); τ_moor: the elastic
/// catenary lines (mooring::evaluate_mooring_line_set). A and B from the hydrodynamic table at
/// the mean draught, plus the critical-fraction damping of CoupledModel::damping_ratio.
/// A tank's outflow (inflow) stops at the exact event V = ε (V = capacity − ε), which switches
/// its network gate (CoupledModel::tank_cutoff_fraction), so V stays in [0, capacity].
///
/// Jacobian (KLU): analytic where the rows are linear or already differentiated (kinematics in
/// ν and y', dynamics in ν and ν̇, the cj terms, the valve actuators), and one-sided
/// differences over the pose columns (p, q: 7 hull + tank evaluations with the network
/// re-solved), each tank volume (one tank re-evaluated, network re-solved) and each valve
/// opening (network re-solved). IDA needs the iteration matrix only for Newton's convergence,
/// not for accuracy.
///
/// The residual, the Jacobian and the roots allocate nothing (preallocated workspace).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "floatdock/simulation/coupled_model.hpp"
#include "floatdock/simulation/dae_system.hpp"

namespace floatdock::simulation {

/// Offsets of the blocks of y (see the file comment).
struct CoupledLayout {
  int position = 0;      ///< p_WDo_W, 3
  int quaternion = 3;    ///< q_WD, 4 (w, x, y, z)
  int velocity = 7;      ///< ν, 6
  int bodies = 1;        ///< 1 (the dock) or 2 (dock and vessel)
  int vessel = -1;       ///< the vessel's block (13: p, q, ν as the dock's), −1 without one
  int tanks = 13;        ///< V, one per tank (after the bodies: 13 × bodies)
  int valves = 0;        ///< θ, one per valve
  int sea = 0;           ///< W_sea, 1 (the last component)
  int size = 0;          ///< total n
  int tank_count = 0, valve_count = 0;  ///< block sizes
  int network_size = 0;  ///< size of the network's solution x = [Q; h] (not in y)
  int cranes = 0;        ///< per rail crane s, u (2 each, after the sea component)
  int crane_count = 0;   ///< number of rail cranes
};

/// How a rail crane moves (CoupledSystem's crane rows).
enum class CraneMode {
  kBraked,  ///< brakes applied: decelerates at its acceleration and holds
  kDriven,  ///< driven to its target x at its travel speed, then holds there
  kFree,    ///< brakes released without drive: rolls under gravity along the rail
};

/// "braked", "driven", "free".
const char* to_string(CraneMode mode);

/// The rail cranes' commands (one entry per CoupledModel::cranes).
struct CraneCommands {
  std::vector<CraneMode> mode;  ///< per crane
  Eigen::VectorXd target;       ///< driven: the target body x (m)
};

/// What ends or marks a run: the event functions of the DAE.
enum class EventKind {
  kTopDeckAwash,       ///< water reaches the top deck at a corner: the dock sinks
  kCapsizeHeel,        ///< |heel| reaches the capsize limit
  kCapsizeTrim,        ///< |trim| reaches the capsize limit
  kPontoonDeck,        ///< the pontoon deck at the centreline immerses or emerges
  kTankEmpty,          ///< a tank empties: outflow stops (direction −1) or restarts (+1)
  kTankFull,           ///< a tank fills: inflow stops (direction −1) or restarts (+1)
  kStopCondition,      ///< a stop condition of the running phase
};

/// The most stop conditions a phase may have (their event slots are fixed, so that the
/// integrator is built once for a whole run).
constexpr int kMaxStopConditions = 8;

/// A quantity a stop condition watches.
enum class StopQuantity {
  kDraftMid,           ///< the dock's mark at L/2 (m)
  kDraftAft,           ///< at the aft end (m)
  kDraftFwd,           ///< at the forward end (m)
  kHeel,               ///< the dock's heel (rad)
  kTrim,               ///< the dock's trim (rad)
  kPontoonFreeboard,   ///< the pontoon deck's least freeboard at the centreline (m)
  kBlockLoadFraction,  ///< Σ block normal forces / the vessel's weight (needs blocks)
};

/// A phase ends when `quantity` crosses `value` (m; heel/trim in rad).
struct StopCondition {
  StopQuantity quantity = StopQuantity::kDraftMid;  ///< what is watched
  double value = 0.0;                               ///< the threshold (m or rad)
};

/// Everything reported at one output time (SI; angles in rad).
struct CoupledOutputs {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< p_WDo_W (m)
  double heel = 0.0, trim = 0.0, yaw = 0.0;             ///< rad (R_WD = Rz Ry Rx)
  double draft_mid = 0.0, draft_aft = 0.0, draft_fwd = 0.0;  ///< mark readings (m)
  Eigen::Matrix<double, 6, 1> velocity = Eigen::Matrix<double, 6, 1>::Zero();  ///< ν
  Eigen::VectorXd tank_volume, tank_level, tank_flow;  ///< per tank: m³, body z (m), m³/s
  Eigen::VectorXd valve_opening, valve_command;        ///< per valve: effective, command (rad)
  Eigen::VectorXd pump_flow, pump_head, pump_speed;    ///< per pump: m³/s, m, effective n
  Eigen::VectorXd link_flow;                           ///< per network link (m³/s)
  Eigen::VectorXd line_tension;                        ///< per mooring line, fairlead (N)
  Eigen::VectorXd crane_position;  ///< per rail crane: body x of its centre of gravity (m)
  Eigen::VectorXd crane_velocity;  ///< per rail crane: speed along the rail, + forward (m/s)
  double gm_t = 0.0, gm_l = 0.0;                       ///< free-surface corrected (m)
  double free_surface_t = 0.0, free_surface_l = 0.0;   ///< GG_fs (m)
  double kg = 0.0;                                     ///< body z of the total CoG (m)
  double displacement = 0.0;                           ///< ρ ∇ (kg)
  double total_mass = 0.0;                             ///< lightship + cranes + water (kg)
  double freeboard_pontoon_cl = 0.0;                   ///< pontoon deck, centreline (m)
  double freeboard_pontoon_wing = 0.0;                 ///< pontoon deck at the walls (m)
  double freeboard_top_deck = 0.0;                     ///< least over the deck (m)
  double water_from_sea = 0.0;                         ///< W_sea (m³)
  double tank_water_total = 0.0;                       ///< Σ V (m³)
  // The vessel (zero / empty without one).
  Eigen::Vector3d vessel_position = Eigen::Vector3d::Zero();  ///< p_WSo_W (m)
  double vessel_heel = 0.0, vessel_trim = 0.0, vessel_yaw = 0.0;  ///< rad
  double vessel_draft_mid = 0.0, vessel_draft_aft = 0.0, vessel_draft_fwd = 0.0;  ///< m
  Eigen::Matrix<double, 6, 1> vessel_velocity = Eigen::Matrix<double, 6, 1>::Zero();  ///< ν_S
  double vessel_displacement = 0.0;                    ///< ρ ∇ of the vessel (kg)
  Eigen::VectorXd rope_tension;                        ///< per rope (N)
  Eigen::VectorXd fender_force;                        ///< per fender (N)
  Eigen::VectorXd block_force;        ///< per block: normal force (N, compression +)
  Eigen::VectorXd block_penetration;  ///< per block: δ (m, + compression; NaN off the hull)
  Eigen::VectorXd block_slip;         ///< per block: slip speed of the vessel on it (m/s)
  double block_load_fraction = 0.0;   ///< the blocks' vertical support / the vessel's weight
  /// GM_T of the dock and the vessel as one rigid system (m, free-surface corrected): the
  /// combined waterplane and displacement against the combined centre of gravity — the
  /// stability once the vessel rests on the blocks (PHYSICS.md §8); 0 without a vessel.
  double gm_t_system = 0.0;
  /// The girder (empty vectors without one; one-way: from the rigid loads; two-way: the
  /// deflection the dynamics saw).
  GirderOutputs girder;
};

/// The coupled DAE of one dock (see the file comment). Holds the model by value (immutable),
/// the actuator commands and malfunctions (changed between integrator calls by `Simulation`),
/// and the workspace.
class CoupledSystem : public DaeSystem {
 public:
  /// Validates the model (InputError) and sizes the workspace.
  explicit CoupledSystem(CoupledModel model);
  ~CoupledSystem() override;
  CoupledSystem(const CoupledSystem&) = delete;
  CoupledSystem& operator=(const CoupledSystem&) = delete;

  const CoupledModel& model() const { return model_; }    ///< the model
  const CoupledLayout& layout() const { return layout_; }  ///< offsets in y

  // --- DaeSystem ---
  int size() const override { return layout_.size; }
  int residual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
               const Eigen::Ref<const Eigen::VectorXd>& yp,
               Eigen::Ref<Eigen::VectorXd> r) override;
  bool has_jacobian() const override { return analytic_jacobian_; }
  /// With false, the dense solver uses IDA's difference quotients (a check of the Jacobian).
  void set_analytic_jacobian(bool on) { analytic_jacobian_ = on; }
  void jacobian_pattern(std::vector<int>& column_starts,
                        std::vector<int>& row_indices) const override;
  int sparse_jacobian_values(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                             const Eigen::Ref<const Eigen::VectorXd>& yp,
                             Eigen::Ref<Eigen::VectorXd> values) override;
  int dense_jacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                     const Eigen::Ref<const Eigen::VectorXd>& yp,
                     Eigen::Ref<Eigen::MatrixXd> J) override;
  int num_roots() const override;
  int roots(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
            const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> g) override;

  // --- events ---
  // Roots (located exactly by IDA): 0 top deck awash, 1 capsize heel, 2 capsize trim, then per
  // tank its empty switch and its full switch, then the stop-condition slots. A tank's switch
  // function is V − ε while it may give water and V − 2ε once it has stopped (restart), and
  // likewise (cap − ε) − V / (cap − 2ε) − V for taking water, so that after a switch the
  // function is ε away from zero. The pontoon-deck immersion is a monitored function checked
  // between outputs (informational).
  /// What root i is.
  EventKind root_kind(int i) const;
  /// Tank index of root i (kTankEmpty / kTankFull), else −1.
  int root_tank(int i) const;
  /// Index in the stop conditions of root i (kStopCondition), else −1.
  int root_stop(int i) const;
  /// Updates every tank's gates from the volumes in y (after a root): a tank that may give
  /// water stops at V ≤ ε, restarts at V ≥ 2ε; likewise for taking water at the full end.
  /// Appends (tank, kind, +1 started / −1 stopped) of each change; returns whether any.
  bool update_tank_gates(const Eigen::Ref<const Eigen::VectorXd>& y,
                         std::vector<std::pair<int, int>>& changes);
  /// Sets the gates from the volumes alone (at the start): gives iff V > ε, takes iff
  /// V < cap − ε.
  void reset_tank_gates(const Eigen::Ref<const Eigen::VectorXd>& y);
  /// Per tank: may give water (1) / may take water (1).
  const std::vector<char>& tank_gives() const { return tank_gives_; }
  const std::vector<char>& tank_takes() const { return tank_takes_; }  ///< see tank_gives
  /// Restores gates saved from tank_gives()/tank_takes().
  void set_tank_gates(const std::vector<char>& gives, const std::vector<char>& takes);
  /// Number of monitored functions: 1 (pontoon deck at the centreline).
  int num_monitors() const { return 1; }
  /// The monitored functions at y (their zero crossings are informational events).
  void monitors(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> g) const;
  /// What monitored function i is (kPontoonDeck).
  EventKind monitor_kind(int /*i*/) const { return EventKind::kPontoonDeck; }
  /// The tank of monitored function i: −1.
  int monitor_tank(int /*i*/) const { return -1; }
  /// Replaces the stop conditions (at most kMaxStopConditions; InputError otherwise).
  void set_stop_conditions(std::vector<StopCondition> conditions);
  /// Capsize limits (rad, > 0). Defaults 15° heel, 5° trim.
  void set_capsize_limits(double heel, double trim);

  // --- actuator commands and malfunctions (rad, relative speed, m²) ---
  /// The commands and malfunctions: valve_opening = commands, pump_speed, pump_failed,
  /// valve_stuck, valve_stuck_opening, power_loss, orifice_area. Boundary heads and factors
  /// in it are overwritten at every evaluation.
  hydraulics::NetworkInputs& commands() { return commands_; }
  const hydraulics::NetworkInputs& commands() const { return commands_; }  ///< read-only
  /// The rail cranes' modes and targets (all braked at their start positions at first).
  CraneCommands& crane_commands() { return crane_commands_; }
  const CraneCommands& crane_commands() const { return crane_commands_; }  ///< read-only

  // --- initial state ---
  /// A state at rest at the given pose, tank volumes and valve openings (rad), and the network
  /// solved there (InputError on bad sizes; the steady solve's status is returned in `message`
  /// when it did not converge, else it is emptied).
  /// With a vessel, `X_WS` is its pose (at rest too); InputError when it is missing or given
  /// without a vessel.
  void initial_state(const Eigen::Vector3d& p_WDo_W, const Eigen::Quaterniond& q_WD,
                     const Eigen::Ref<const Eigen::VectorXd>& volumes,
                     const Eigen::Ref<const Eigen::VectorXd>& valve_openings,
                     const std::optional<core::Pose>& X_WS, Eigen::Ref<Eigen::VectorXd> y,
                     std::string& message);
  /// Re-solves the network at y by the steady solver from the last solution (after a command
  /// change); returns false with a message when it does not converge.
  bool solve_network(const Eigen::Ref<const Eigen::VectorXd>& y, std::string& message);
  /// The network's last accepted solution [Q; h] (the warm start of the next solve).
  const Eigen::VectorXd& network_state() const;
  /// Restores a saved network solution (size network_size, finite).
  void set_network_state(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// Two-way girder coupling: the last accepted deflection per station (the warm start of the
  /// next evaluation); empty otherwise.
  Eigen::VectorXd girder_state() const;
  /// Restores a saved deflection (girder_state()'s size; an empty vector is ignored).
  void set_girder_state(const Eigen::Ref<const Eigen::VectorXd>& w);
  /// The warm starts of the inner solves beyond network_state() and girder_state(), which
  /// with them make the next evaluations repeat bit for bit: the network's current iterate
  /// [Q; h] (the start of the next residual's solve, which evaluate_outputs may have moved off
  /// the accepted one); two-way girder: the current deflection and the springs of the
  /// factorised tangent; per mooring line: converged (1/0), H and V at the fairlead (the
  /// catenary's Newton start). The catenaries converge to ~1e-10 from any start, so their
  /// bits depend on it.
  Eigen::VectorXd warm_starts() const;
  /// Restores warm_starts() (InputError unless it has this model's size and is finite).
  void set_warm_starts(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// The stop conditions of the running phase.
  const std::vector<StopCondition>& stop_conditions() const { return stops_; }
  /// The girder's stations (m), empty without a girder.
  Eigen::VectorXd girder_stations() const;
  /// Numeric factorisations of the girder's stiffness so far (0 without a girder).
  long girder_factorizations() const;
  /// The y' consistent with y: F is linear in y', ∂F/∂y' = diag(I₇, M + A, I, …) except that
  /// the rail cranes couple the dock's ν̇ and their u̇, so y' = −(∂F/∂y')⁻¹ F(t, y, 0) (after
  /// a discontinuity IDA restarts from it).
  void consistent_derivative(const Eigen::Ref<const Eigen::VectorXd>& y,
                             Eigen::Ref<Eigen::VectorXd> yp);
  /// All ones: every component of y is differential.
  Eigen::VectorXd differential_mask() const;
  /// Absolute tolerances per component (SI units of y) times `scale`.
  Eigen::VectorXd absolute_tolerances(double scale) const;
  /// √((n − n_c)/n), n_c the rail cranes' 2 states each: IDA's error norm is a root mean
  /// square over all n components, so states that are idle (braked cranes: no error) would
  /// loosen the others' error control by √(n/(n − n_c)). The simulation scales its relative
  /// and absolute tolerances by this factor: the dock's states keep the error control they have
  /// without cranes (and the same steps), and a moving crane's errors count like the others'.
  double tolerance_factor() const;

  // --- outputs ---
  /// Evaluates the reported quantities at (y, y'); allocates into `out` on first use only.
  void evaluate_outputs(const Eigen::Ref<const Eigen::VectorXd>& y,
                        const Eigen::Ref<const Eigen::VectorXd>& yp, CoupledOutputs& out);

  /// Number of residual evaluations since construction (all callers).
  long residual_count() const { return residual_count_; }

 private:
  struct Workspace;
  CoupledModel model_;
  CoupledLayout layout_;
  hydraulics::NetworkInputs commands_;
  CraneCommands crane_commands_;
  std::vector<StopCondition> stops_;
  std::vector<char> tank_gives_, tank_takes_;  // discrete tank gates (see update_tank_gates)
  double capsize_heel_ = 0.2617993877991494;  // 15°
  double capsize_trim_ = 0.08726646259971647;  // 5°
  std::unique_ptr<Workspace> ws_;
  long residual_count_ = 0;
  bool analytic_jacobian_ = true;
  // Jacobian pattern and slots (built once).
  std::vector<int> column_starts_, row_indices_;
  // Per boundary node: the links at it, with +1 when the link's positive flow enters the node.
  std::vector<std::vector<std::pair<int, double>>> boundary_links_;

  void build_pattern();
  void evaluate_body_state(const Eigen::Ref<const Eigen::VectorXd>& y);
  void evaluate_tanks_only(const Eigen::Ref<const Eigen::VectorXd>& y);
  void crane_rows(const Eigen::Ref<const Eigen::VectorXd>& y,
                  const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r);
  void fill_rail_masses(const Eigen::Ref<const Eigen::VectorXd>& y,
                        const Eigen::Ref<const Eigen::VectorXd>& yp);
  void body_rows(const Eigen::Ref<const Eigen::VectorXd>& y,
                 const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r);
  void prepare_network_inputs(const Eigen::Ref<const Eigen::VectorXd>& y);
  double block_load_fraction(const Eigen::Ref<const Eigen::VectorXd>& y);
  bool evaluate_blocks(const Eigen::Ref<const Eigen::VectorXd>& y);
  bool two_way() const;
  void restore_inner_solutions();
  void girder_loads(const Eigen::Ref<const Eigen::VectorXd>& y,
                    const Eigen::Ref<const Eigen::VectorXd>& yp, bool blocks);
  bool solve_girder(const Eigen::Ref<const Eigen::VectorXd>& y,
                    const Eigen::Ref<const Eigen::VectorXd>& yp);
  void balance_rows(const Eigen::Ref<const Eigen::VectorXd>& y,
                    const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r);
  bool solve_network_state(const Eigen::Ref<const Eigen::VectorXd>& y);
  bool full_residual(const Eigen::Ref<const Eigen::VectorXd>& y,
                     const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r);
  void assemble_jacobian(double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                         const Eigen::Ref<const Eigen::VectorXd>& yp);
};

}  // namespace floatdock::simulation
