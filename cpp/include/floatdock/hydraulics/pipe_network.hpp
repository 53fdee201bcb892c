#pragma once
/// @file pipe_network.hpp
/// The quasi-static ballast piping network (docs/physics.md §6): its description (`NetworkSpec`),
/// the immutable model built from it (`PipeNetwork`), the per-evaluation inputs
/// (`NetworkInputs`: boundary heads, valve openings, pump speeds, malfunctions), the workspace,
/// and the residual rows with their analytic sparse Jacobian, usable as the algebraic rows of
/// the coupled IDA DAE (docs/architecture.md) and by the standalone steady solver
/// (steady_solver.hpp).
///
/// Unknowns (the state x, size `state_size()`): x = [Q (one per link, m³/s, positive from its
/// `from` node to its `to` node); h (one per junction, m, piezometric head in the earth frame)].
/// Boundary nodes (tanks, sea chests, outlets) have heads given as inputs.
///
/// Rows (size `state_size()`): r = [one per link; one per junction], in the same order:
/// - link l from node i to node j:  r_l = a_l(D) · D − R_l(Q_l), with
///     D = h_i − h_j (+ H_pump(Q, n) for a pump; boundary losses: see below),
///     R_l(Q) the link's head-loss law at full opening (m),
///     a_l(D) = γ_b,l(D) · (γ_c,l(D) · κ_l + κ_leak,l) ∈ [0, 1] its opening factor, where
///     κ_l = R_open/R(θ) is the ratio of the open to the actual resistance (1 for pipes and
///     pumps; K_open/K(θ) for a valve; (A/A_nom)² for an orifice), γ_c ∈ [0, 1] the check
///     valve's one-sided factor (1 for other links) and γ_b ∈ [0, 1] the boundary nodes'
///     one-sided factors (tank empty/full cut-off, see below), which act on the leak too: an
///     empty tank gives nothing, a full one takes nothing.
///   For a ≥ 0 this is the exact law a·D = R(Q) ⇔ D = R(Q)/a: fully open it is the head form
///   h_i − h_j = ΔH(Q); at a → 0 it tends continuously to R(Q) = 0 ⇔ Q = 0, and it never
///   divides by K(θ) → ∞. ∂r/∂Q = a ∂D/∂Q − R'(Q) is never zero because R'(Q) > 0 (the
///   laminar branch of pipes and the regularised Q|Q| below). κ_leak = g_leak · R'(0) gives
///   a closed link the tiny linear conductance g_leak (Q = g_leak · D, `closed_link_conductance`,
///   default 1e-9 m²/s, as EPANET's 1e-8 ft²/s closed-link law), which keeps the head of a
///   section closed off on all sides defined (otherwise its head level is arbitrary and the
///   Jacobian singular).
/// - junction k:  r_k = Σ Q(links into k) − Σ Q(links out of k)  (m³/s).
///
/// Laws:
/// - pipe: R(Q) = (L/D)/(2 g A²) (ν A/D)² ψ(Re) sign(Q) + K/(2 g A²) φ(Q), Re = |Q| D/(ν A),
///   ψ = f Re² (friction.hpp: Darcy–Weisbach with Colebrook–White or Swamee–Jain, laminar
///   branch); K the fittings' sum (Idelchik, "Handbook of Hydraulic Resistance", 3rd ed. 1996,
///   ch. 1: Δh = K V²/(2g)).
/// - butterfly valve: R = K_open/(2 g A²) φ(Q), κ(θ) = K_open/K(θ) with K(θ) interpolated in its
///   table linearly in ln K between table openings (monotone; Idelchik diagram 9-17 gives such
///   curves), the table's last opening being π/2 (κ = 1), κ = κ(θ₁)(θ/θ₁)⁴ from the smallest table
///   opening θ₁ down to κ(0) = 0 (closed) unless the table has an entry at 0: a cracking
///   disc's flow area grows as 1 − cos θ ≈ θ²/2, so κ = (A/A_open)² ∝ θ⁴ and the flow
///   Q ∝ √κ ∝ θ² starts smoothly (continuous at θ₁).
/// - check valve: as a fixed valve of loss coefficient K (> 0) with γ = s(D/δ), a C¹ step
///   from 0 at D ≤ 0 to 1 at D ≥ δ (`check_valve_band`): no reverse flow, and a·D is
///   monotone in D.
/// - pump: D = h_i − h_j + H(Q, n), H = n² H₀ + n a₁ Q + a₂ φ(Q) (affinity laws: Karassik et
///   al., "Pump Handbook", 4th ed., §2.1; H = H₀ + a₁Q + a₂Q² at n = 1), R = 0. A stopped,
///   failed or unpowered pump has n = 0: H = a₂ φ(Q) (a₂ < 0), a passive resistance |a₂|Q|Q|.
///   A running pump's H is H_eff, limited beyond its run-out flow and by cavitation ("Pump
///   limits" below).
/// - orifice / hole: Q = C_d A √(2 g Δh) (Idelchik ch. 4) written as R = φ(Q)/(2 g C_d² A_nom²),
///   κ = (A/A_nom)² with A the current hole area (an input, 0 = no hole).
/// - φ(Q) = Q √(Q² + Q_ε²), the regularised Q|Q| (relative difference (Q_ε/Q)²/2; φ'(0) = Q_ε),
///   Q_ε = v_ε A (`regularisation_velocity` v_ε, default 1e-3 m/s; pumps: `pump_regularisation_fraction` (default 1e-6) × rated flow, which
///   moves the curve by a₂Q_ε²/2 ≈ 1e-12 m). A closed link's flow is resolved to about the
///   solve tolerance / R'(0).
///
/// Boundary losses (docs/physics.md §6): where a pipe, valve or check valve meets a boundary
/// node b (the network's heads are total heads; a boundary node is a reservoir at rest), the
/// link's head-loss law gains K_b V²/(2g) on the link's own area, with K_b = K_in,b (the
/// entrance loss: flow out of b into the link; `NodeSpec::entrance_loss_coefficient`, default
/// 0.5, a sharp-edged flush inlet) or K_out,b (the exit loss: flow from the link into b, whose
/// velocity head is lost; `exit_loss_coefficient`, default 1.0, a submerged exit), Idelchik
/// diagrams 3-1 and 4-1; White, "Fluid Mechanics", 7th ed., §6.9. Written smoothly in the flow
/// direction as R_b(Q) = (K_s φ(Q) + K_d Q²)/(2 g A²), with K_s = (K_out + K_in)/2 and K_d =
/// ±(K_out − K_in)/2 (+ for flow into b): for |Q| ≫ Q_ε it is K_in or K_out times Q|Q|, and it is
/// C^∞ and increasing in Q. It enters the link's row as r_l = a_l(D)·D − R_l(Q) − (κ_l +
/// κ_leak,l)·R_b(Q): fully open, D = R_b(Q) + R_l(Q)/(κ + κ_leak), so the boundary loss adds to
/// the valve's K(θ) instead of being scaled by it; a closed or gated link still tends to Q = 0;
/// and a·D stays monotone in D (the one-sided factors do not multiply R_b). Orifices (C_d
/// already holds the jet's contraction) and pumps (no bore; their nozzles are in the curve)
/// have none.
///
/// Pump limits (docs/physics.md §6). A running pump (n > 0) delivers along its curve only
/// within the curve's valid range and as long as its suction allows; its row is the smooth
/// minimum of three laws, each in metres of head,
///   r = smin(smin(a, b_run), b_cav),  a = D + H(Q, n)  (the curve: D = h_i − h_j),
///   b_run = 10 n²H₀ (1 − Q/(n Q_max))  (run-out: zero at n Q_max),
///   b_cav = NPSH_a − NPSH_r(Q, n)      (cavitation: zero where the suction just suffices),
/// smin(a, b) = min(a, b) where |a − b| ≥ ε, a − (ε − (b − a))²/(4ε) between (C¹), ε =
/// `limit_band` × n² H₀. So r = 0 is the curve while Q < n Q_max and NPSH_a > NPSH_r; else the
/// flow is held at n Q_max (the curve continues vertically at its run-out flow Q_max,
/// `LinkSpec::max_flow`, default kDefaultRunoutRatio × rated flow, n Q_max at speed n by
/// affinity), or at the flow where NPSH_a = NPSH_r, whatever head the rest of the network
/// would leave: the head the pump gives is then less than its curve's, H_eff = H − (a − r)
/// (`pump_heads`). NPSH available at the pump's inlet (its `from` node, head h_s):
///   NPSH_a = (p_atm − p_v)/(ρ g) + h_s − z_p
/// (z_p the pump's elevation in the earth frame, an input; h_s a total head that already holds
/// every loss upstream of the inlet), NPSH required NPSH_r(Q, n) = NPSH_R (n² + (Q/Q_r)²)/2
/// (NPSH_R at the rated point, `LinkSpec::npsh_required`, 0: not checked; affinity-consistent,
/// rising with flow, half of NPSH_R at shut-off). A stopped pump (n = 0) has neither limit.
/// Where b_cav weighs in, the row depends on h_s beyond h_s − h_j, so ∂r/∂h_from ≠ −∂r/∂h_to
/// (the steady solver then factorises the full Jacobian).
///
/// Valves: the table must reach π/2 (fully open) — a table that stops short is an error, not
/// an extrapolation; below its smallest opening θ₁ > 0 the quartic to closed above (an entry
/// at 0 instead gives the closed valve's finite K: a valve that does not seal).
///
/// Boundary nodes: tank nodes (head = the tank's water level in the earth frame + its air
/// pressure head; vents: the air head is 0 for a vented tank and is an input otherwise),
/// sea chests (the sea head at the chest, 0 when submerged) and outlets (0 when submerged, the
/// outlet elevation in the earth frame above water). Each boundary node b has two factors in
/// [0, 1]: `outflow_factor` (1: the node can give water; 0: it cannot, e.g. a tank at its
/// suction bell or a sea chest above the water) and `inflow_factor` (1: it can take water;
/// 0: it cannot, e.g. a full tank whose vent does not overflow). They act on every non-pump
/// link attached to b through γ: with p, n the factors allowing flow in the positive and
/// negative link direction, γ_b(D) = n + (p − n) s(·) with the step on [0, δ] when p > n and on
/// [−δ, 0] when p < n (`gate_band` δ), which keeps a·D monotone. The coupled simulation sets
/// them to 0 or 1 at the exact events where a tank empties or fills (simulation/
/// coupled_system.hpp): "a tank never goes below empty or above full".
///
/// Malfunctions are inputs: `pump_failed` and `power_loss` force n = 0, `valve_stuck` replaces
/// the commanded opening by `valve_stuck_opening`, a hole is an orifice link from a tank to a
/// sea chest whose area is set in `orifice_area`.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "floatdock/hydraulics/friction.hpp"

namespace floatdock::hydraulics {

/// What a node is.
enum class NodeKind {
  kJunction,  ///< unknown head, continuity row
  kTank,      ///< boundary: tank water level + air head
  kSeaChest,  ///< boundary: sea head at the chest
  kOutlet,    ///< boundary: overboard discharge
};

/// What a link is.
enum class LinkKind {
  kPipe,        ///< Darcy–Weisbach pipe with fittings
  kValve,       ///< butterfly (motorised) valve with a K(opening) table
  kCheckValve,  ///< non-return valve, open from → to
  kPump,        ///< centrifugal pump delivering from → to
  kOrifice,     ///< orifice or hole, Q = C_d A √(2 g Δh)
};

/// Entrance loss coefficient of a sharp-edged inlet flush with the wall of a large reservoir
/// (Idelchik, "Handbook of Hydraulic Resistance", 3rd ed. 1996, diagram 3-1: 0.5; a well-rounded
/// bell-mouth 0.03–0.05, a re-entrant pipe up to 1.0).
inline constexpr double kSharpEntranceLoss = 0.5;
/// Exit loss coefficient of a submerged discharge into a large reservoir: the velocity head is
/// lost (Borda–Carnot sudden expansion to rest; Idelchik diagram 4-1; White §6.9: K = 1).
inline constexpr double kSubmergedExitLoss = 1.0;
/// Default run-out flow as a multiple of the rated flow: the upper end of the preferred
/// operating region, 70–120 % of the best-efficiency flow (ANSI/HI 9.6.3-2017), about where a
/// manufacturer's published curve ends.
inline constexpr double kDefaultRunoutRatio = 1.2;
/// Suction specific speed S = n √Q / NPSH^(3/4) (rpm, m³/s, m) of the default NPSH_R: 165,
/// i.e. 8,500 in US units (rpm, gpm, ft; × 51.64), the Hydraulic Institute's recommended upper
/// limit for a reliable impeller (ANSI/HI 9.6.1); Karassik et al., "Pump Handbook", §2.1.
inline constexpr double kDefaultSuctionSpecificSpeed = 165.0;
/// Rotational speed of the default NPSH_R, rpm: a four-pole motor on 50 Hz.
inline constexpr double kDefaultPumpRpm = 1450.0;
/// The default NPSH required at the rated point (m) of a pump of rated flow Q_r (m³/s):
/// NPSH_R = (n √Q_r / S)^(4/3) with n = kDefaultPumpRpm, S = kDefaultSuctionSpecificSpeed.
double default_npsh_required(double rated_flow);

/// A node of a network description.
struct NodeSpec {
  std::string name;                    ///< unique among nodes and links
  NodeKind kind = NodeKind::kJunction; ///< what it is
  /// Boundary nodes: K of the flow out of the node into a link (≥ 0).
  double entrance_loss_coefficient = kSharpEntranceLoss;
  /// Boundary nodes: K of the flow from a link into the node (≥ 0).
  double exit_loss_coefficient = kSubmergedExitLoss;
};

/// A link of a network description; only the fields of its kind are used.
struct LinkSpec {
  std::string name;                  ///< unique among nodes and links
  LinkKind kind = LinkKind::kPipe;   ///< what it is
  std::string from;                  ///< node name; positive flow from → to
  std::string to;                    ///< node name
  double diameter = 0.0;             ///< pipe, valve, check valve: inner diameter, m (> 0)
  double length = 0.0;               ///< pipe: m (> 0)
  double roughness = 0.0;            ///< pipe: absolute roughness ε, m (≥ 0)
  double loss_coefficient = 0.0;     ///< pipe: fittings' K (≥ 0); check valve: K open (> 0)
  std::vector<double> valve_opening; ///< valve: table openings, rad, ascending in [0, π/2]
  std::vector<double> valve_loss_coefficient;  ///< valve: K at each opening (> 0, non-increasing)
  double shutoff_head = 0.0;         ///< pump: H₀, m (> 0)
  double head_linear = 0.0;          ///< pump: a₁, s/m²
  double head_quadratic = 0.0;       ///< pump: a₂, s²/m⁵ (< 0)
  double rated_flow = 0.0;           ///< pump: rated flow, m³/s (> 0), sets Q_ε
  /// pump: run-out flow Q_max at rated speed, m³/s (> rated flow; default
  /// kDefaultRunoutRatio × rated flow)
  std::optional<double> max_flow;
  /// pump: NPSH required at the rated point, m (≥ 0; 0: no cavitation check; default
  /// default_npsh_required(rated_flow))
  std::optional<double> npsh_required;
  /// pump: the impeller's position (body frame, m), for its elevation (the coupled simulation)
  std::array<double, 3> position{0.0, 0.0, 0.0};
  double discharge_coefficient = 0.61;  ///< orifice: C_d (> 0; sharp-edged orifice ≈ 0.61)
  double area = 0.0;                 ///< orifice: nominal (largest) area A_nom, m² (> 0)
};

/// Physical constants and regularisation of the network laws.
struct NetworkOptions {
  FrictionLaw friction_law = FrictionLaw::kColebrookWhite;  ///< turbulent friction formula
  double kinematic_viscosity = 1.19e-6;  ///< ν, m²/s (sea water at 15 °C, ITTC 7.5-02-01-03)
  double g = 9.80665;                    ///< gravity, m/s²
  double regularisation_velocity = 1e-3; ///< v_ε of φ(Q), m/s
  double pump_regularisation_fraction = 1e-6;  ///< pumps' Q_ε as a fraction of rated flow
  double check_valve_band = 0.01;        ///< δ of the check-valve step, m of head
  double gate_band = 0.01;               ///< δ of the boundary in/outflow factors, m of head
  double closed_link_conductance = 1e-9; ///< g_leak of a closed link, m²/s
  double density = 1025.0;               ///< ρ of the water, kg/m³ (NPSH)
  double atmospheric_pressure = 101325.0;///< p_atm on the free surfaces, Pa (NPSH)
  /// p_v, Pa (NPSH): fresh water at 15 °C, 1.705 kPa (IAPWS-IF97); sea water ~2 % lower
  double vapour_pressure = 1700.0;
  /// ε of the pumps' smooth minima (the limits), as a fraction of n² H₀: their laws are exact
  /// where they differ by more than ε
  double limit_band = 0.01;
};

/// A network description: nodes, links, options. Validated by `build_pipe_network`.
struct NetworkSpec {
  std::vector<NodeSpec> nodes;  ///< at least 2
  std::vector<LinkSpec> links;  ///< at least 1
  NetworkOptions options;       ///< constants
};

/// Per-link model data, precomputed at build (SI units).
struct LinkModel {
  LinkKind kind = LinkKind::kPipe;  ///< what it is
  int from = -1;                    ///< node index
  int to = -1;                      ///< node index
  int kind_index = -1;  ///< index among the valves / pumps / orifices (else −1)
  double area = 0.0;             ///< flow area A, m² (orifice: A_nom)
  double q_epsilon = 0.0;        ///< Q_ε of φ, m³/s
  double minor_resistance = 0.0; ///< K/(2gA²) or 1/(2g C_d² A²), s²/m⁵
  double friction_coefficient = 0.0;  ///< pipe: (L/D)/(2gA²)(νA/D)², m
  double reynolds_per_flow = 0.0;     ///< pipe: D/(νA), s/m³
  double relative_roughness = 0.0;    ///< pipe: ε/D
  double leak_factor = 0.0;           ///< κ_leak = g_leak R'(0)
  double shutoff_head = 0.0, head_linear = 0.0, head_quadratic = 0.0;  ///< pump curve
  double rated_flow = 0.0;     ///< pump: Q_r, m³/s
  double max_flow = 0.0;       ///< pump: Q_max, m³/s
  double npsh_required = 0.0;  ///< pump: NPSH_R, m (0: no cavitation check)
  /// Boundary losses R_b = boundary_loss φ(Q) + boundary_loss_skew Q² (s²/m⁵): see the file
  /// comment (0 for links not attached to a boundary node, pumps and orifices).
  double boundary_loss = 0.0;
  double boundary_loss_skew = 0.0;  ///< see boundary_loss
  int table_begin = 0;  ///< valve: first entry in PipeNetwork::valve_table_*
  int table_end = 0;    ///< valve: one past the last
};

/// The immutable network model: topology, component laws and index maps. Build it with
/// `build_pipe_network`; evaluate it with the free functions below.
struct PipeNetwork {
  NetworkOptions options;               ///< constants
  std::vector<std::string> node_names;  ///< all nodes, in spec order
  std::vector<NodeKind> node_kinds;     ///< per node
  /// per node: its junction index (kind junction) or its boundary index (other kinds)
  std::vector<int> node_unknown;
  std::vector<std::string> link_names;  ///< all links, in spec order
  std::vector<LinkModel> links;         ///< per link
  std::vector<int> junction_nodes;      ///< node index of each junction
  std::vector<int> boundary_nodes;      ///< node index of each boundary node
  std::vector<int> valve_links;         ///< link index of each valve
  std::vector<int> pump_links;          ///< link index of each pump
  std::vector<int> orifice_links;       ///< link index of each orifice
  std::vector<double> valve_table_opening;  ///< rad, concatenated tables
  std::vector<double> valve_table_kappa;    ///< K_open/K at each table opening
  std::vector<double> orifice_nominal_area; ///< A_nom per orifice, m²
  std::vector<double> pump_rated_flow;      ///< per pump, m³/s
  std::vector<double> pump_max_flow;        ///< per pump: run-out flow at rated speed, m³/s
  std::vector<double> pump_npsh_required;   ///< per pump: NPSH_R at the rated point, m
  std::vector<std::array<double, 3>> pump_position;  ///< per pump, body frame, m
  std::vector<double> boundary_entrance_loss;  ///< per boundary node: K_in
  std::vector<double> boundary_exit_loss;      ///< per boundary node: K_out

  // Jacobian pattern (CSC over the state columns) and the slot of each entry.
  std::vector<int> column_starts;  ///< size state_size() + 1
  std::vector<int> row_indices;    ///< size nnz
  std::vector<int> slot_link_flow;   ///< per link: (row l, column Q_l)
  std::vector<int> slot_link_from;   ///< per link: (row l, column h_from) or −1
  std::vector<int> slot_link_to;     ///< per link: (row l, column h_to) or −1
  std::vector<int> slot_from_continuity;  ///< per link: (row of junction from, column Q_l) or −1
  std::vector<int> slot_to_continuity;    ///< per link: (row of junction to, column Q_l) or −1
  // ∂r/∂(boundary heads) pattern (CSC over the boundary nodes).
  std::vector<int> boundary_column_starts;  ///< size boundary_count() + 1
  std::vector<int> boundary_row_indices;    ///< size of its nnz
  std::vector<int> boundary_slot_from;  ///< per link: slot for its from boundary node or −1
  std::vector<int> boundary_slot_to;    ///< per link: slot for its to boundary node or −1

  int node_count() const { return static_cast<int>(node_names.size()); }   ///< nodes
  int link_count() const { return static_cast<int>(links.size()); }        ///< links
  int junction_count() const { return static_cast<int>(junction_nodes.size()); }  ///< junctions
  int boundary_count() const { return static_cast<int>(boundary_nodes.size()); }  ///< boundaries
  int valve_count() const { return static_cast<int>(valve_links.size()); }   ///< valves
  int pump_count() const { return static_cast<int>(pump_links.size()); }     ///< pumps
  int orifice_count() const { return static_cast<int>(orifice_links.size()); }  ///< orifices
  /// Unknowns = rows = links + junctions.
  int state_size() const { return link_count() + junction_count(); }
  /// Nonzeros of the Jacobian pattern.
  int jacobian_nonzeros() const { return static_cast<int>(row_indices.size()); }
  /// Index of a node by name (InputError if none).
  int node_index(const std::string& name) const;
  /// Index of a link by name (InputError if none).
  int link_index(const std::string& name) const;
};

/// Validates `spec` and builds the model. Throws InputError naming the node or link, the field,
/// the value and what was expected: duplicate names, links to unknown nodes, a link from a node
/// to itself, dangling (unconnected) nodes, a network without a boundary node, non-positive
/// diameters/lengths/areas, negative roughness or K, bad valve tables, pump curves that do not
/// fall (a₂ ≥ 0), run-out flows not above the rated flow, negative NPSH or boundary K, valve
/// tables that do not reach π/2, non-finite numbers, bad options.
PipeNetwork build_pipe_network(const NetworkSpec& spec);

/// Inputs of one evaluation; sizes from the model (see `default_inputs`).
struct NetworkInputs {
  Eigen::VectorXd boundary_head;   ///< per boundary node, m (earth frame)
  Eigen::VectorXd outflow_factor;  ///< per boundary node, [0, 1]; 1 = can give water
  Eigen::VectorXd inflow_factor;   ///< per boundary node, [0, 1]; 1 = can take water
  Eigen::VectorXd valve_opening;   ///< per valve, commanded opening, rad (0 closed, π/2 open)
  Eigen::VectorXd pump_speed;      ///< per pump, relative speed n (1 = rated, 0 = stopped)
  Eigen::VectorXd orifice_area;    ///< per orifice, current area, m² (0 = no hole)
  std::vector<bool> pump_failed;   ///< per pump: failed (n forced to 0)
  std::vector<bool> valve_stuck;   ///< per valve: stuck at `valve_stuck_opening`
  Eigen::VectorXd valve_stuck_opening;  ///< per valve, rad (used where stuck)
  bool power_loss = false;         ///< all pumps stopped
  /// per pump: elevation z_p of the impeller in the earth frame (the frame of the heads), m
  Eigen::VectorXd pump_elevation;
};

/// Inputs sized for `network`: heads 0, factors 1, valves fully open (π/2), pumps at n = 1,
/// orifices at their nominal area, no malfunction, pump elevations = their positions' z (a
/// body frame that is the earth frame).
NetworkInputs default_inputs(const PipeNetwork& network);

/// Throws InputError unless every input has the model's size, is finite and in range
/// (factors in [0, 1], openings in [0, π/2], speeds ≥ 0, areas ≥ 0).
void check_inputs(const PipeNetwork& network, const NetworkInputs& inputs);

/// Effective valve opening (rad): the stuck opening when stuck, else the command, clamped.
double effective_valve_opening(const NetworkInputs& inputs, int valve);
/// Effective pump speed: 0 when failed or on power loss, else the command.
double effective_pump_speed(const NetworkInputs& inputs, int pump);
/// κ(θ) = K_open/K(θ) of valve `valve` at opening `opening` (rad) and dκ/dθ (1/rad).
void valve_kappa(const PipeNetwork& network, int valve, double opening, double& kappa,
                 double& dkappa_dopening);

/// Preallocated buffers of the evaluation (sized for one model).
struct NetworkWorkspace {
  explicit NetworkWorkspace(const PipeNetwork& network);
  Eigen::VectorXd link_kappa;  ///< κ per link at the current inputs
  Eigen::VectorXd pump_speed;  ///< effective n per pump
  /// The pumps' run-out and cavitation limits act (true, the model); false: the curves alone,
  /// a stage of the steady solver's fallback (steady_solver.hpp)
  bool pump_limits = true;
};

/// Evaluates the residual rows r(x) (see the file comment). Allocates nothing.
/// @param x  state [Q; h], size state_size().
/// @param r  output, size state_size().
void network_residual(const PipeNetwork& network, NetworkWorkspace& workspace,
                      const NetworkInputs& inputs, const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> r);

/// Evaluates the residual and the Jacobian ∂r/∂x in the order of the model's pattern
/// (`column_starts`, `row_indices`). Allocates nothing.
/// @param r       output, size state_size().
/// @param values  output, size jacobian_nonzeros().
void network_residual_jacobian(const PipeNetwork& network, NetworkWorkspace& workspace,
                               const NetworkInputs& inputs,
                               const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::VectorXd> values);

/// ∂r/∂(boundary heads) in the order of `boundary_column_starts`/`boundary_row_indices`
/// (the coupling of the network rows to tank levels and the pose). Allocates nothing.
/// @param values  output, size boundary_row_indices.size().
void network_boundary_jacobian(const PipeNetwork& network, NetworkWorkspace& workspace,
                               const NetworkInputs& inputs,
                               const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> values);

/// Pump heads H_eff at the state (the curve less what the run-out and cavitation limits take:
/// the head the pump gives, h_to − h_from at a solution), m, per pump.
void pump_heads(const PipeNetwork& network, const NetworkInputs& inputs,
                const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> heads);

/// Per pump at the state: NPSH available and required (m; see the file comment), and the
/// limits' flags (1 or 0), naming the law that binds a running pump (the least of the three):
/// `runout` where it is b_run (the flow held at n Q_max), `cavitating` where it is b_cav
/// (NPSH_R > 0: the flow held where NPSH_a = NPSH_r, the curve would need more). Allocates
/// nothing.
void pump_conditions(const PipeNetwork& network, const NetworkInputs& inputs,
                     const Eigen::Ref<const Eigen::VectorXd>& x,
                     Eigen::Ref<Eigen::VectorXd> npsh_available,
                     Eigen::Ref<Eigen::VectorXd> npsh_required, Eigen::Ref<Eigen::VectorXd> runout,
                     Eigen::Ref<Eigen::VectorXd> cavitating);

/// Net inflow Σ Q into each boundary node (m³/s, + into the tank / sea), per boundary node.
/// Linear in x: the tank volume rates V̇ of the coupled DAE.
void boundary_inflows(const PipeNetwork& network, const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> inflows);

/// Head at every node (m): junctions from x, boundaries from the inputs.
void node_heads(const PipeNetwork& network, const NetworkInputs& inputs,
                const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> heads);

/// A starting state: flows at 1 m/s in pipes and open valves (closed valves and orifices: 0;
/// pumps: n × rated flow), heads at the mean boundary head (EPANET's start, Rossman 2000, §D).
void initial_state(const PipeNetwork& network, const NetworkInputs& inputs,
                   Eigen::Ref<Eigen::VectorXd> x);

}  // namespace floatdock::hydraulics
