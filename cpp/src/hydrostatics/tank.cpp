#include "floatdock/hydrostatics/tank.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "floatdock/core/errors.hpp"
#include "floatdock/geometry/mesh_validation.hpp"
#include "floatdock/hydrostatics/monotone_root.hpp"

namespace floatdock::hydrostatics {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string tank_label(const std::string& name) { return "tank '" + name + "'"; }

void require_name(const std::string& name) {
  if (name.empty()) throw InputError("tank name: empty; expected a non-empty name");
}

std::string format_point(const Eigen::Vector3d& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ", " + format_number(p.z()) +
         ")";
}

// Throws only on failure, so that the success path builds no string (allocation-free).
void require_finite_pose(const Tank& tank, const FloatingPose& pose) {
  if (std::isfinite(pose.z_origin) && std::isfinite(pose.heel) && std::isfinite(pose.trim)) return;
  throw InputError(tank_label(tank.name()) + ": pose (z_origin " + format_number(pose.z_origin) +
                   " m, heel " + format_number(pose.heel) + " rad, trim " +
                   format_number(pose.trim) + " rad) is not finite; expected finite numbers");
}

void require_workspace_for(const Tank& tank, const TankWorkspace& workspace) {
  if (workspace.vertices.rows() == tank.mesh().num_vertices()) return;
  throw InputError(tank_label(tank.name()) + ": workspace sized for " +
                   std::to_string(workspace.vertices.rows()) + " vertices, the tank has " +
                   std::to_string(tank.mesh().num_vertices()) +
                   "; expected a TankWorkspace built for this tank");
}

// The tank at one pose: vertices in E axes relative to the tank's centroid (into the workspace),
// the centroid's E position, and the E-z extent of the vertices relative to that centroid.
struct PlacedTank {
  Eigen::Matrix3d R;    // R_EB
  Eigen::Vector3d c_E;  // E position of the tank's solid centroid (m)
  double z_low = 0.0;   // lowest vertex, E z relative to c_E (m)
  double z_high = 0.0;  // highest vertex, E z relative to c_E (m)
};

PlacedTank place(const Tank& tank, const FloatingPose& pose, TankWorkspace& workspace) {
  PlacedTank placed;
  placed.R = rotation_of(pose);
  placed.c_E = placed.R * tank.centroid();
  placed.c_E.z() += pose.z_origin;
  const geometry::VertexArray& local_B = tank.centred_vertices();
  placed.z_low = std::numeric_limits<double>::infinity();
  placed.z_high = -placed.z_low;
  for (Eigen::Index i = 0; i < local_B.rows(); ++i) {
    const Eigen::Vector3d p = placed.R * local_B.row(i).transpose();
    workspace.vertices.row(i) = p.transpose();
    placed.z_low = std::min(placed.z_low, p.z());
    placed.z_high = std::max(placed.z_high, p.z());
  }
  return placed;
}

// Body z at which the plane z_local = u (E axes, relative to the centroid) meets the body-z line
// through the centroid: the body offset (0, 0, s) has local E z = R(2,2) s.
double level_on_sounding_line(const Tank& tank, const PlacedTank& placed, double u) {
  const double cos_tilt = placed.R(2, 2);
  if (std::abs(cos_tilt) <= 1e-12) return kNaN;
  return tank.centroid().z() + u / cos_tilt;
}

void clear_free_surface(TankState& state) {
  state.free_surface_area = 0.0;
  state.free_surface_centroid_E.setZero();
  state.i_t = state.i_l = state.i_tl = 0.0;
  state.free_surface_moment_t = state.free_surface_moment_l = 0.0;
}

void set_empty(const Tank& tank, const PlacedTank& placed, const TankWorkspace& workspace,
               TankState& state) {
  state.fill = TankFill::kEmpty;
  state.level = placed.c_E.z() + placed.z_low;
  state.level_body = level_on_sounding_line(tank, placed, placed.z_low);
  state.volume = 0.0;
  state.mass = 0.0;
  // The first water collects at the lowest vertices.
  const double band = 1e-9 * (placed.z_high - placed.z_low);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (Eigen::Index i = 0; i < workspace.vertices.rows(); ++i) {
    if (workspace.vertices(i, 2) <= placed.z_low + band) {
      sum += workspace.vertices.row(i).transpose();
      ++count;
    }
  }
  const Eigen::Vector3d p = sum / std::max(count, 1);
  state.centroid_E = placed.c_E + p;
  state.centroid_body = tank.centroid() + placed.R.transpose() * p;
  clear_free_surface(state);
  state.water.reset();
  state.iterations = 0;
  state.converged = true;
}

void set_full(const Tank& tank, const PlacedTank& placed, TankState& state) {
  state.fill = TankFill::kFull;
  state.level = placed.c_E.z() + placed.z_high;
  state.level_body = level_on_sounding_line(tank, placed, placed.z_high);
  state.volume = tank.capacity();
  state.mass = tank.density() * tank.capacity();
  state.centroid_E = placed.c_E;
  state.centroid_body = tank.centroid();
  clear_free_surface(state);
  // The solid, z relative to the plane through the highest vertex, no section.
  state.water.reset();
  state.water.volume = tank.capacity();
  state.water.first_moment =
      tank.capacity() * Eigen::Vector3d(placed.c_E.x(), placed.c_E.y(), -placed.z_high);
  state.iterations = 0;
  state.converged = true;
}

// A partly filled tank from the geometric integrals `clip` below the plane z_local = u (x, y
// relative to the centroid; z relative to the plane), for the water volume `volume`.
void set_partial(const Tank& tank, const PlacedTank& placed, double u, const ClippedIntegrals& clip,
                 double volume, TankState& state) {
  const double mu = tank.permeability();
  const double cx = placed.c_E.x(), cy = placed.c_E.y();
  state.fill = TankFill::kPartial;
  state.level = placed.c_E.z() + u;
  state.level_body = level_on_sounding_line(tank, placed, u);
  state.volume = volume;
  state.mass = tank.density() * volume;
  Eigen::Vector3d p = Eigen::Vector3d(0.0, 0.0, u);  // centroid relative to c_E, E axes
  if (clip.volume > 0.0) {
    p = clip.first_moment / clip.volume;
    p.z() += u;
  }
  state.centroid_E = placed.c_E + p;
  state.centroid_body = tank.centroid() + placed.R.transpose() * p;
  // Free surface: moments about its own centroid from the centred sums (no cancellation against
  // the tank's distance from E's origin).
  clear_free_surface(state);
  const double A = clip.area;
  if (A > 0.0) {
    const double xf = clip.area_x / A, yf = clip.area_y / A;
    state.free_surface_area = A;
    state.free_surface_centroid_E = Eigen::Vector2d(cx + xf, cy + yf);
    state.i_l = clip.area_xx - A * xf * xf;
    state.i_t = clip.area_yy - A * yf * yf;
    state.i_tl = clip.area_xy - A * xf * yf;
    state.free_surface_moment_t = tank.density() * mu * state.i_t;
    state.free_surface_moment_l = tank.density() * mu * state.i_l;
  }
  // The water's sums in E coordinates (shift x, y by the centroid; z is already relative to the
  // plane), times μ.
  ClippedIntegrals& w = state.water;
  w.volume = mu * clip.volume;
  w.first_moment =
      mu * Eigen::Vector3d(clip.first_moment.x() + cx * clip.volume,
                           clip.first_moment.y() + cy * clip.volume, clip.first_moment.z());
  w.area = mu * A;
  w.area_x = mu * (clip.area_x + cx * A);
  w.area_y = mu * (clip.area_y + cy * A);
  w.area_xx = mu * (clip.area_xx + 2.0 * cx * clip.area_x + cx * cx * A);
  w.area_yy = mu * (clip.area_yy + 2.0 * cy * clip.area_y + cy * cy * A);
  w.area_xy = mu * (clip.area_xy + cx * clip.area_y + cy * clip.area_x + cx * cy * A);
}

// Solid angle of the triangle a, b, c seen from the origin (Van Oosterom & Strackee 1983):
// tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (b·c)|a| + (c·a)|b|); positive when the origin
// is behind the triangle (on the side opposite to its counter-clockwise normal).
double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2.0 * std::atan2(numerator, denominator);
}

// Generalised winding number of a closed outward mesh at q: 1 inside, 0 outside.
double winding_number(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& q) {
  double total = 0.0;
  for (Eigen::Index t = 0; t < mesh.num_triangles(); ++t) {
    total +=
        solid_angle(mesh.vertex(mesh.triangles(t, 0)) - q, mesh.vertex(mesh.triangles(t, 1)) - q,
                    mesh.vertex(mesh.triangles(t, 2)) - q);
  }
  return total / (4.0 * kPi);
}

void require_table(const SoundingTable& table) {
  const std::size_t n = table.level.size();
  if (n >= 2 && table.volume.size() == n) return;
  throw InputError("sounding table of " + tank_label(table.tank) + ": " + std::to_string(n) +
                   " levels and " + std::to_string(table.volume.size()) +
                   " volumes; expected at least 2 of each, as many volumes as levels");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Model

Tank::Tank(std::string name, geometry::TriangleMesh mesh, double permeability, double density)
    : name_(std::move(name)),
      mesh_(std::move(mesh)),
      permeability_(permeability),
      density_(density) {
  require_name(name_);
  const std::string who = tank_label(name_);
  if (!(std::isfinite(permeability_) && permeability_ > 0.0 && permeability_ <= 1.0)) {
    throw InputError(who + ": permeability " + format_number(permeability_) +
                     " is outside (0, 1]; expected 0 < permeability ≤ 1");
  }
  if (!(std::isfinite(density_) && density_ > 0.0)) {
    throw InputError(who + ": density " + format_number(density_) +
                     " kg/m³; expected a finite density > 0");
  }
  geometry::validate_closed_mesh(mesh_, who);
  const geometry::MeshIntegrals integrals = geometry::mesh_integrals(mesh_);
  mesh_volume_ = integrals.volume;
  capacity_ = permeability_ * mesh_volume_;
  centroid_ = integrals.centroid;
  bounds_ = geometry::mesh_bounds(mesh_);
  centred_vertices_ = mesh_.vertices.rowwise() - centroid_.transpose();
}

Tank box_tank(const std::string& name, double x_min, double x_max, double y_min, double y_max,
              double z_min, double z_max, double permeability, double density) {
  require_name(name);
  const double lo[3] = {x_min, y_min, z_min}, hi[3] = {x_max, y_max, z_max};
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (std::isfinite(lo[k]) && std::isfinite(hi[k]) && hi[k] > lo[k]) continue;
    throw InputError(tank_label(name) + ": " + axis[k] + "_max " + format_number(hi[k]) +
                     " m and " + axis[k] + "_min " + format_number(lo[k]) +
                     " m; expected finite bounds with " + axis[k] + "_max > " + axis[k] + "_min");
  }
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  // Vertex k has the maximum x if bit 0, y if bit 1, z if bit 2 (as geometry::box_hull).
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.row(k) << ((k & 1) ? x_max : x_min), ((k & 2) ? y_max : y_min),
        ((k & 4) ? z_max : z_min);
  }
  mesh.triangles.resize(12, 3);
  mesh.triangles << 0, 2, 3, 0, 3, 1,  // bottom (−z)
      4, 5, 7, 4, 7, 6,                // top (+z)
      0, 1, 5, 0, 5, 4,                // y_min side (−y)
      2, 6, 7, 2, 7, 3,                // y_max side (+y)
      0, 4, 6, 0, 6, 2,                // x_min end (−x)
      1, 3, 7, 1, 7, 5;                // x_max end (+x)
  return Tank(name, std::move(mesh), permeability, density);
}

void check_tank_inside_hull(const Tank& tank, const geometry::Hull& hull) {
  const std::string where =
      tank_label(tank.name()) + ": outside the hull '" + hull.source() + "': ";
  const auto& hb = hull.bounds();
  const double slack = 1e-9 * (hb.row(1) - hb.row(0)).norm();
  const geometry::TriangleMesh& mesh = tank.mesh();
  for (Eigen::Index i = 0; i < mesh.num_vertices(); ++i) {
    const Eigen::Vector3d p = mesh.vertex(i);
    for (int k = 0; k < 3; ++k) {
      if (p(k) < hb(0, k) - slack || p(k) > hb(1, k) + slack) {
        throw InputError(where + "vertex " + format_point(p) +
                         " m (body frame) lies outside the hull's bounds " +
                         format_point(hb.row(0).transpose()) + " – " +
                         format_point(hb.row(1).transpose()) +
                         " m; expected the tank inside the hull");
      }
    }
  }
  const double offset = 1e-6 * (tank.bounds().row(1) - tank.bounds().row(0)).norm();
  const double weights[4][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                {2.0 / 3, 1.0 / 6, 1.0 / 6},
                                {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                {1.0 / 6, 1.0 / 6, 2.0 / 3}};
  for (Eigen::Index t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertex(mesh.triangles(t, 0));
    const Eigen::Vector3d b = mesh.vertex(mesh.triangles(t, 1));
    const Eigen::Vector3d c = mesh.vertex(mesh.triangles(t, 2));
    const Eigen::Vector3d inward = -(b - a).cross(c - a).normalized();
    for (const auto& w : weights) {
      const Eigen::Vector3d q = w[0] * a + w[1] * b + w[2] * c + offset * inward;
      const double winding = winding_number(hull.mesh(), q);
      if (!(winding >= 0.5)) {
        throw InputError(where + "the tank's point " + format_point(q) +
                         " m (body frame) is outside the hull (winding number " +
                         format_number(winding) + "); expected the tank inside the hull");
      }
    }
  }
}

const char* to_string(TankFill fill) {
  switch (fill) {
    case TankFill::kEmpty:
      return "empty";
    case TankFill::kPartial:
      return "partial";
    case TankFill::kFull:
      return "full";
  }
  return "unknown";
}

TankWorkspace::TankWorkspace(const Tank& tank) : vertices(tank.mesh().num_vertices(), 3) {
  vertices.setZero();
}

// ---------------------------------------------------------------------------------------------
// Evaluation

void evaluate_tank(const Tank& tank, const FloatingPose& pose, double volume,
                   TankWorkspace& workspace, TankState& state) {
  const double capacity = tank.capacity();
  if (!std::isfinite(volume)) {
    throw InputError(tank_label(tank.name()) + ": volume " + format_number(volume) +
                     " m³ is not finite; expected 0 ≤ volume ≤ capacity " +
                     format_number(capacity) + " m³");
  }
  if (volume < -kTankVolumeTolerance * capacity) {
    throw InputError(tank_label(tank.name()) + ": volume " + format_number(volume) +
                     " m³ is negative; expected 0 ≤ volume ≤ capacity " + format_number(capacity) +
                     " m³");
  }
  if (volume > (1.0 + kTankVolumeTolerance) * capacity) {
    throw InputError(tank_label(tank.name()) + ": volume " + format_number(volume) +
                     " m³ exceeds capacity " + format_number(capacity) + " m³");
  }
  require_finite_pose(tank, pose);
  require_workspace_for(tank, workspace);
  const PlacedTank placed = place(tank, pose, workspace);
  if (volume <= 0.0) {
    set_empty(tank, placed, workspace, state);
    return;
  }
  if (volume >= capacity) {
    set_full(tank, placed, state);
    return;
  }
  // μ V_clip(u) − V_w = 0 for the plane z_local = u, dV_w/du = μ A(u) (rtsafe). Tolerances:
  // the volume to 1e-13 relative, the level to 1e-14 of the tank's E height. The centred sums'
  // round-off is ~1e-16 of V_w, so the volume test normally stops the solve; where it cannot,
  // the bracket closes on the noise band (≪ 1e-14 of the height) within a few steps.
  const double mu = tank.permeability();
  ClippedIntegrals clip;
  double evaluated_at = kNaN;
  int evaluations = 0;
  auto residual = [&](double u, double& f, double& df) {
    clip.reset();
    accumulate_below_plane(workspace.vertices, tank.mesh().triangles, u, clip);
    evaluated_at = u;
    ++evaluations;
    f = mu * clip.volume - volume;
    df = mu * clip.area;
  };
  const double height = placed.z_high - placed.z_low;
  const MonotoneRootResult root =
      solve_monotone_root(residual, placed.z_low, placed.z_high, 1e-14 * height, 1e-13 * volume);
  if (root.x != evaluated_at) {
    double f = 0.0, df = 0.0;
    residual(root.x, f, df);
  }
  set_partial(tank, placed, root.x, clip, volume, state);
  state.iterations = evaluations;
  state.converged = root.converged;
}

void evaluate_tank_at_level(const Tank& tank, const FloatingPose& pose, double level,
                            TankWorkspace& workspace, TankState& state) {
  if (!std::isfinite(level)) {
    throw InputError(tank_label(tank.name()) + ": level " + format_number(level) +
                     " m is not finite; expected a finite earth-frame level");
  }
  require_finite_pose(tank, pose);
  require_workspace_for(tank, workspace);
  const PlacedTank placed = place(tank, pose, workspace);
  const double u = level - placed.c_E.z();
  if (u <= placed.z_low) {
    set_empty(tank, placed, workspace, state);
    return;
  }
  if (u >= placed.z_high) {
    set_full(tank, placed, state);
    return;
  }
  ClippedIntegrals clip;
  accumulate_below_plane(workspace.vertices, tank.mesh().triangles, u, clip);
  const double volume = std::min(tank.permeability() * clip.volume, tank.capacity());
  set_partial(tank, placed, u, clip, volume, state);
  state.iterations = 1;
  state.converged = true;
}

TankSet::TankSet(std::vector<Tank> tanks) : tanks_(std::move(tanks)) {
  for (std::size_t i = 0; i < tanks_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (tanks_[i].name() == tanks_[j].name()) {
        throw InputError(tank_label(tanks_[i].name()) + ": the name is used by tanks " +
                         std::to_string(j) + " and " + std::to_string(i) +
                         "; expected unique tank names");
      }
    }
  }
}

std::size_t TankSet::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < tanks_.size(); ++i) {
    if (tanks_[i].name() == name) return i;
  }
  throw InputError(tank_label(name) + ": no such tank; expected one of the " +
                   std::to_string(tanks_.size()) + " tanks of the set");
}

double TankSet::total_capacity() const {
  double total = 0.0;
  for (const Tank& tank : tanks_) total += tank.capacity();
  return total;
}

void check_tanks_inside_hull(const TankSet& tanks, const geometry::Hull& hull) {
  for (const Tank& tank : tanks.tanks()) check_tank_inside_hull(tank, hull);
}

TankSetWorkspace::TankSetWorkspace(const TankSet& set) {
  tanks.reserve(set.size());
  for (const Tank& tank : set.tanks()) tanks.emplace_back(tank);
  states.resize(set.size());
}

void evaluate_tanks(const TankSet& tanks, const FloatingPose& pose,
                    const Eigen::Ref<const Eigen::VectorXd>& volumes, TankSetWorkspace& workspace) {
  if (volumes.size() != static_cast<Eigen::Index>(tanks.size()) ||
      workspace.tanks.size() != tanks.size() || workspace.states.size() != tanks.size()) {
    throw InputError("tank volumes: " + std::to_string(volumes.size()) + " values for " +
                     std::to_string(tanks.size()) + " tanks (workspace for " +
                     std::to_string(workspace.tanks.size()) +
                     "); expected one volume per tank and a workspace built for the set");
  }
  workspace.total_mass = 0.0;
  workspace.total_mass_moment_E.setZero();
  for (std::size_t i = 0; i < tanks.size(); ++i) {
    TankState& state = workspace.states[i];
    evaluate_tank(tanks[i], pose, volumes[static_cast<Eigen::Index>(i)], workspace.tanks[i], state);
    workspace.total_mass += state.mass;
    workspace.total_mass_moment_E += state.mass * state.centroid_E;
  }
}

FreeSurfaceCorrection free_surface_correction(const std::vector<TankState>& states, double rho,
                                              double displaced_volume) {
  if (!(std::isfinite(rho) && rho > 0.0)) {
    throw InputError("free-surface correction: rho " + format_number(rho) +
                     " kg/m³; expected a finite density > 0");
  }
  if (!(std::isfinite(displaced_volume) && displaced_volume > 0.0)) {
    throw InputError("free-surface correction: displaced volume " +
                     format_number(displaced_volume) + " m³; expected a finite volume > 0");
  }
  FreeSurfaceCorrection out;
  for (const TankState& s : states) {
    out.transverse += s.free_surface_moment_t;
    out.longitudinal += s.free_surface_moment_l;
  }
  out.transverse /= rho * displaced_volume;
  out.longitudinal /= rho * displaced_volume;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Sounding tables

SoundingTable sounding_table(const Tank& tank, int num_levels) {
  if (num_levels < 2) {
    throw InputError("sounding table of " + tank_label(tank.name()) + ": " +
                     std::to_string(num_levels) + " levels; expected at least 2");
  }
  const double bottom = tank.bounds()(0, 2), top = tank.bounds()(1, 2);
  std::vector<double> levels(static_cast<std::size_t>(num_levels));
  for (int k = 0; k < num_levels; ++k) {
    levels[static_cast<std::size_t>(k)] =
        k + 1 == num_levels ? top : bottom + (top - bottom) * k / (num_levels - 1);
  }
  return sounding_table(tank, levels);
}

SoundingTable sounding_table(const Tank& tank, const std::vector<double>& levels) {
  const std::string who = "sounding table of " + tank_label(tank.name());
  if (levels.size() < 2) {
    throw InputError(who + ": " + std::to_string(levels.size()) + " levels; expected at least 2");
  }
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (!std::isfinite(levels[k]) || (k > 0 && !(levels[k] > levels[k - 1]))) {
      throw InputError(who + ": level[" + std::to_string(k) + "] = " + format_number(levels[k]) +
                       " m; expected finite, strictly ascending levels");
    }
  }
  SoundingTable table;
  table.tank = tank.name();
  table.level = levels;
  const std::size_t n = levels.size();
  for (auto* column : {&table.volume, &table.lcg, &table.tcg, &table.vcg, &table.free_surface_area,
                       &table.i_t, &table.i_l}) {
    column->resize(n);
  }
  // Upright with the body origin on the water plane: E coincides with the body frame.
  const FloatingPose upright{0.0, 0.0, 0.0};
  TankWorkspace workspace(tank);
  TankState state;
  for (std::size_t k = 0; k < n; ++k) {
    evaluate_tank_at_level(tank, upright, levels[k], workspace, state);
    table.volume[k] = state.volume;
    table.lcg[k] = state.centroid_body.x();
    table.tcg[k] = state.centroid_body.y();
    table.vcg[k] = state.centroid_body.z();
    table.free_surface_area[k] = state.free_surface_area;
    table.i_t[k] = state.i_t;
    table.i_l[k] = state.i_l;
  }
  // Clipping round-off must not make the column decrease.
  for (std::size_t k = 1; k < n; ++k) {
    table.volume[k] = std::max(table.volume[k], table.volume[k - 1]);
  }
  return table;
}

double volume_at_level(const SoundingTable& table, double level) {
  require_table(table);
  const std::vector<double>& z = table.level;
  const double slack = 1e-9 * (z.back() - z.front());
  if (!(std::isfinite(level) && level >= z.front() - slack && level <= z.back() + slack)) {
    throw InputError("sounding table of " + tank_label(table.tank) + ": level " +
                     format_number(level) + " m is outside the table's levels [" +
                     format_number(z.front()) + ", " + format_number(z.back()) + "] m");
  }
  const double x = std::clamp(level, z.front(), z.back());
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), x) - z.begin()), z.size() - 1);
  const std::size_t k = i - 1;  // z[k] ≤ x < z[k + 1], or the last interval
  const double s = (x - z[k]) / (z[k + 1] - z[k]);
  return table.volume[k] + s * (table.volume[k + 1] - table.volume[k]);
}

double level_at_volume(const SoundingTable& table, double volume) {
  require_table(table);
  const std::vector<double>& v = table.volume;
  const double slack = kTankVolumeTolerance * std::max(std::abs(v.back()), std::abs(v.front()));
  if (!(std::isfinite(volume) && volume >= v.front() - slack && volume <= v.back() + slack)) {
    throw InputError("sounding table of " + tank_label(table.tank) + ": volume " +
                     format_number(volume) + " m³ is outside the table's volumes [" +
                     format_number(v.front()) + ", " + format_number(v.back()) + "] m³");
  }
  const double x = std::clamp(volume, v.front(), v.back());
  // The last entry with v[k] ≤ x: the highest level of a flat stretch.
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin()) - 1;
  if (k + 1 >= v.size()) return table.level.back();
  const double s = (x - v[k]) / (v[k + 1] - v[k]);
  return table.level[k] + s * (table.level[k + 1] - table.level[k]);
}

}  // namespace floatdock::hydrostatics
