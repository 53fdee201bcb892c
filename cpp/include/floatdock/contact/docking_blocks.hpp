#pragma once
/// @file docking_blocks.hpp
/// Docking-block contact between the dock D and the vessel S (docs/physics.md §4): blocks standing
/// on the dock, the vessel's hull bottom given by its height map z_bottom(x, y) (vessel body
/// frame, geometry/height_map.hpp), the normal law and friction of block_law.hpp. The forces on
/// the two bodies are equal and opposite; each body's wrench is about its own origin, expressed
/// in W (F_Do_W, F_So_W), as mooring::DockVesselLoads.
///
/// Geometry of block b (names as docs/notation.md; all vectors in W unless suffixed):
///   n      = R_WD n_D                                    cap normal (unit, toward the vessel)
///   p_T    = X_WD (p_DB_D + Δz_b n_D)                    top (cap centre), Δz_b the top offset
///   q      = X_WS⁻¹ p_T = (x, y, z)                      the top in the vessel frame
///   p_Bot  = X_WS (x, y, z_bottom(x, y))                 the vessel's bottom on the vessel-z
///                                                        line through the top
///   d      = p_T − p_Bot = (z − z_bottom) ẑ_S,   δ = d · n          penetration (m)
/// δ > 0 is compression. For a flat bottom and a relative tilt θ between the cap and the bottom,
/// δ is the overlap along n to within a factor cos²θ (0.4 % at 3.6°), exact for parallel
/// faces. z_bottom = NaN (the block is outside the vessel's footprint) means no contact.
/// Penetration rate (exact time derivative of δ for bodies moving with their velocities and
/// the top offset changing at Δż_b; ∇h = (∂z_bottom/∂x, ∂z_bottom/∂y) by central differences
/// of the bilinear map):
///   q̇ = R_WSᵀ (v_T − v_S(p_T)),   v_T = v_D(p_T) + Δż_b n,
///   δ̇ = (q̇_z − ∇h · q̇_xy)(ẑ_S · n) + (ω_S × d) · n + d · (ω_D × n),
/// with v_B(p) = R_WB v_WBo_B + ω_B × (p − p_WBo) the velocity of body B's material point at p
/// and ω_B = R_WB w_WB_B. Both forces act at the contact point C = p_T − d/2 (midway between the
/// cap and the hull bottom), so the two wrenches cancel exactly about any common point:
///   on the vessel  f = F_n(δ, δ̇) n + f_t,   on the dock −f,
/// F_n from normal_force(), f_t = regularised_coulomb_friction(μ, F_n, v_t, v_reg) with the
/// slip velocity v_t = (I − n nᵀ)(v_S(C) − v_D(C)) of the vessel relative to the dock at C.
/// The normal force acts along the cap normal (the cap is shaped to the hull), not along the
/// hull's surface normal.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "floatdock/contact/block_law.hpp"
#include "floatdock/core/pose.hpp"
#include "floatdock/core/wrench.hpp"
#include "floatdock/geometry/height_map.hpp"

namespace floatdock::contact {

/// One docking block on the dock.
struct Block {
  std::string name;
  /// Top (cap) centre, dock frame (m): the point that meets the hull.
  Eigen::Vector3d p_DB_D = Eigen::Vector3d::Zero();
  /// Cap normal toward the vessel, dock frame (normalised by build_docking_blocks).
  Eigen::Vector3d n_D = Eigen::Vector3d::UnitZ();
  /// Cap area (m², > 0): for the cap pressure output F_n / A.
  double cap_area = 0.0;
  /// Normal spring and damping law.
  BlockLaw law;
  /// Coulomb friction coefficient μ (≥ 0) between the cap and the hull.
  double friction_coefficient = 0.0;
};

/// Options shared by all blocks.
struct DockingBlocksOptions {
  /// v_reg (m/s, > 0) of the regularised Coulomb friction (block_law.hpp).
  double slip_velocity_scale = 1.0e-3;
};

/// The model: the blocks and the options. Immutable once built.
struct DockingBlocks {
  std::vector<Block> blocks;
  DockingBlocksOptions options;
  std::size_t size() const { return blocks.size(); }
};

/// Checks each block (name non-empty and unique, finite p_DB_D, non-zero n_D — normalised —,
/// cap_area > 0, the law (BlockLaw::validate), μ finite and ≥ 0) and the options
/// (slip_velocity_scale > 0); throws InputError "block '<name>': <field>: <value> ...;
/// expected ...". An empty block list is a valid model (no contact).
DockingBlocks build_docking_blocks(std::vector<Block> blocks,
                                   const DockingBlocksOptions& options = {});

/// Pose and velocity of a rigid body B, with the velocity as in dynamics::rigid_body.hpp
/// (ν = (v_WBo_B, w_WB_B), body axes).
struct BodyState {
  core::Pose X_WB;                                    ///< pose of B in W
  Eigen::Vector3d v_WBo_B = Eigen::Vector3d::Zero();  ///< velocity of B's origin, B axes (m/s)
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();   ///< angular velocity, B axes (rad/s)
};

/// Per-block results of the last evaluation (preallocated, one entry per block).
struct DockingBlocksWorkspace {
  explicit DockingBlocksWorkspace(const DockingBlocks& model);
  std::vector<unsigned char> over_hull;   ///< 1 when z_bottom exists above the block
  std::vector<unsigned char> in_contact;  ///< 1 when δ > 0
  std::vector<double> penetration;        ///< δ (m): > 0 compression, ≤ 0 gap; NaN off the hull
  std::vector<double> penetration_rate;   ///< δ̇ (m/s); NaN off the hull
  std::vector<double> normal_force;       ///< F_n (N, ≥ 0, compression positive)
  std::vector<double> normal_stiffness;   ///< ∂F_n/∂δ (N/m)
  std::vector<double> normal_damping;     ///< ∂F_n/∂δ̇ (N·s/m)
  std::vector<double> cap_pressure;       ///< F_n / cap area (Pa)
  std::vector<double> slip_speed;         ///< |v_t| (m/s); 0 off the hull
  std::vector<double> friction_force;     ///< |f_t| (N), ≤ μ F_n
  std::vector<Eigen::Vector3d> p_WC_W;    ///< contact point C (m), W; the top p_T off the hull
  std::vector<Eigen::Vector3d> v_slip_W;  ///< slip velocity v_t of the vessel on the block, W
  std::vector<Eigen::Vector3d> f_SC_W;    ///< force on the vessel at C (N), W; the dock: −f
  std::vector<Eigen::Vector3d> f_DC_D;    ///< force on the dock at C (N), dock axes
};

/// The blocks' loads on the two bodies.
struct DockingBlockLoads {
  core::Wrench F_Do_W;        ///< on the dock, about its origin, in W (N, N·m)
  core::Wrench F_So_W;        ///< on the vessel, about its origin, in W (N, N·m)
  int blocks_in_contact = 0;  ///< blocks with δ > 0
};

/// A deflection of the vessel's bottom along its body z (m, + up), read at vessel body x: the
/// hull girder's (the two-way coupling of the flexible vessel). The bottom at a block is then
/// z_bottom(x, y) + w(x): the penetration loses what the hull girder rises there.
class BottomDeflection {
 public:
  virtual ~BottomDeflection() = default;
  /// w at vessel body x (m).
  virtual double at(double x) const = 0;
};

/// The blocks' loads with the dock and the vessel in the states `dock`, `vessel` and the
/// vessel's bottom `vessel_bottom` (vessel body frame). `top_offset` (m, along n_D; e.g. the
/// girder deflection at the block) and `top_offset_rate` (m/s) are empty (zero) or one value
/// per block. `bottom_deflection` (may be null) moves the vessel's bottom (its rate is not
/// included in δ̇, as the top offset's rate is when not given). Fills `workspace`;
/// allocation-free. InputError for offsets of another size.
DockingBlockLoads evaluate_docking_blocks(
    const DockingBlocks& model, DockingBlocksWorkspace& workspace, const BodyState& dock,
    const BodyState& vessel, const geometry::HeightMap& vessel_bottom,
    const Eigen::Ref<const Eigen::VectorXd>& top_offset = Eigen::VectorXd(),
    const Eigen::Ref<const Eigen::VectorXd>& top_offset_rate = Eigen::VectorXd(),
    const BottomDeflection* bottom_deflection = nullptr);

/// The last evaluation's block reactions as point loads on the dock girder (the
/// structure::BeamLoads convention): positions = x of each block's top p_DB_D (dock body x, m),
/// forces = the dock-z component of the force on the dock (N, + up, so negative under a
/// vessel). The horizontal (friction) components and their moment about the girder axis are
/// not included. Both outputs have one entry per block (InputError otherwise). Allocation-free.
void block_beam_point_loads(const DockingBlocks& model, const DockingBlocksWorkspace& workspace,
                            Eigen::Ref<Eigen::VectorXd> positions,
                            Eigen::Ref<Eigen::VectorXd> forces);

}  // namespace floatdock::contact
