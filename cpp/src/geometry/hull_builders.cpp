#include "floatdock/geometry/hull_builders.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace floatdock::geometry {

Hull box_hull(double length, double breadth, double depth) {
  require_positive("box length (m)", length);
  require_positive("box breadth (m)", breadth);
  require_positive("box depth (m)", depth);
  TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  const double y = breadth / 2.0;
  // Vertex k has x = L if bit 0, y = +B/2 if bit 1, z = D if bit 2.
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.row(k) << ((k & 1) ? length : 0.0), ((k & 2) ? y : -y), ((k & 4) ? depth : 0.0);
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.triangles.resize(12, 3);
  mesh.triangles << 0, 2, 3, 0, 3, 1,  // bottom z = 0 (normal −z)
      4, 5, 7, 4, 7, 6,                // deck z = D (+z)
      0, 1, 5, 0, 5, 4,                // starboard side y = −B/2 (−y)
      2, 6, 7, 2, 7, 3,                // port side y = +B/2 (+y)
      0, 4, 6, 0, 6, 2,                // transom x = 0 (−x)
      1, 3, 7, 1, 7, 5;                // bow x = L (+x)
  return Hull(std::move(mesh), "Hull.box");
}

namespace {

using Triangle = std::array<std::int32_t, 3>;

TriangleMesh mesh_of(const std::vector<Eigen::Vector3d>& points,
                     const std::vector<Triangle>& triangles) {
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v) {
    mesh.vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) mesh.triangles(static_cast<Eigen::Index>(t), k) = triangles[t][k];
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// The offsets mesher, shared by offsets_hull and wigley_hull. data/vessels/make_rv115.py holds a
// Python mirror of it that must produce the same vertices and triangles in the same order:
// change both together.

// Half-breadths below this fraction of the largest are taken as zero (on the centreplane).
constexpr double kZeroHalfBreadthFraction = 1e-9;
// Largest table accepted (stations × waterlines), to keep indices and memory bounded.
constexpr double kMaxTableEntries = 1e7;

class OffsetsMesher {
 public:
  OffsetsMesher(const std::vector<double>& x, const std::vector<double>& z,
                const Eigen::MatrixXd& half_breadths, std::string where)
      : x_(x),
        z_(z),
        m_(static_cast<int>(x.size())),
        n_(static_cast<int>(z.size())),
        where_(std::move(where)) {
    const double largest = half_breadths.maxCoeff();
    if (!(largest > 0.0)) {
      throw InputError(where_ + ": every half-breadth is zero; expected a hull with breadth");
    }
    h_ = half_breadths;
    for (Eigen::Index i = 0; i < h_.rows(); ++i) {
      for (Eigen::Index j = 0; j < h_.cols(); ++j) {
        if (h_(i, j) < kZeroHalfBreadthFraction * largest) h_(i, j) = 0.0;
      }
    }
  }

  TriangleMesh build() {
    add_vertices();
    add_skins();
    // Caps: flat bottom (first waterline, normal −z), deck (last waterline, +z), transom
    // (first station, −x), bow end (last station, +x).
    std::vector<Entry> bottom, deck, aft, fore;
    for (int i = 0; i < m_; ++i) bottom.push_back({i, 0}), deck.push_back({i, n_ - 1});
    for (int j = 0; j < n_; ++j) aft.push_back({0, j}), fore.push_back({m_ - 1, j});
    add_cap(bottom, true);
    add_cap(deck, false);
    add_cap(aft, false);
    add_cap(fore, true);
    compact();
    check_manifold();
    return mesh_of(points_, triangles_);
  }

 private:
  struct Entry {
    int i, j;  // station, waterline
  };

  bool is_zero(Entry e) const { return h_(e.i, e.j) == 0.0; }
  int flat(Entry e) const { return e.i * n_ + e.j; }

  // One vertex per entry on the centreplane, else a port and a starboard vertex.
  void add_vertices() {
    port_.assign(static_cast<std::size_t>(m_ * n_), -1);
    starboard_.assign(port_.size(), -1);
    for (int i = 0; i < m_; ++i) {
      for (int j = 0; j < n_; ++j) {
        const Entry e{i, j};
        const double y = h_(i, j);
        port_[flat(e)] = add_point(e, y);
        starboard_[flat(e)] = is_zero(e) ? port_[flat(e)] : add_point(e, -y);
      }
    }
  }

  std::int32_t add_point(Entry e, double y) {
    points_.emplace_back(x_[e.i], y, z_[e.j]);
    entry_of_point_.push_back(e);
    return static_cast<std::int32_t>(points_.size() - 1);
  }

  // A triangle given in the port orientation (outward = +y), and its starboard mirror.
  void add_skin_triangle(Entry a, Entry b, Entry c) {
    triangles_.push_back({port_[flat(a)], port_[flat(b)], port_[flat(c)]});
    triangles_.push_back({starboard_[flat(a)], starboard_[flat(c)], starboard_[flat(b)]});
  }

  void add_skins() {
    for (int i = 0; i + 1 < m_; ++i) {
      for (int j = 0; j + 1 < n_; ++j) {
        // The cell's corners in the order a, d, c, b, which is counter-clockwise seen from +y:
        // a = (i, j), d = (i, j+1), c = (i+1, j+1), b = (i+1, j).
        const std::array<Entry, 4> q{Entry{i, j}, Entry{i, j + 1}, Entry{i + 1, j + 1},
                                     Entry{i + 1, j}};
        std::array<bool, 4> zero{};
        int zeros = 0;
        for (int k = 0; k < 4; ++k) zeros += (zero[k] = is_zero(q[k])) ? 1 : 0;
        if (zeros == 4) continue;  // no breadth anywhere in the cell
        if (zeros == 3) {
          // Keep the triangle of the one corner with breadth and its two neighbours; the other
          // triangle has three zero corners, lies on the centreplane and is left out.
          const int k = static_cast<int>(std::find(zero.begin(), zero.end(), false) - zero.begin());
          add_skin_triangle(q[(k + 3) % 4], q[k], q[(k + 1) % 4]);
          continue;
        }
        // Diagonal a–c (q0–q2) or b–d (q1–q3). Never one joining two zeros: its four triangles
        // (port and starboard) would share it. Else the shorter one in 3D (the in-plane parts of
        // the two diagonals are equal, so compare the differences in half-breadth).
        bool diagonal_ac;
        if (zero[0] && zero[2]) {
          diagonal_ac = false;
        } else if (zero[1] && zero[3]) {
          diagonal_ac = true;
        } else {
          const double along_ac = std::abs(h_(q[2].i, q[2].j) - h_(q[0].i, q[0].j));
          const double along_bd = std::abs(h_(q[1].i, q[1].j) - h_(q[3].i, q[3].j));
          diagonal_ac = along_ac <= along_bd;
        }
        if (diagonal_ac) {
          add_skin_triangle(q[0], q[1], q[2]);
          add_skin_triangle(q[2], q[3], q[0]);
        } else {
          add_skin_triangle(q[1], q[2], q[3]);
          add_skin_triangle(q[3], q[0], q[1]);
        }
      }
    }
  }

  // A planar cap along a row of entries: strips between consecutive entries, each the trapezoid
  // port(k), starboard(k), starboard(k+1), port(k+1) (a triangle where one end is on the
  // centreplane, nothing where both are). That cycle is outward for the deck (entries along x)
  // and the transom (entries along z); `reverse` flips it for the bottom and the bow end.
  void add_cap(const std::vector<Entry>& row, bool reverse) {
    auto add = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
      triangles_.push_back(reverse ? Triangle{a, c, b} : Triangle{a, b, c});
    };
    for (std::size_t k = 0; k + 1 < row.size(); ++k) {
      const Entry e0 = row[k], e1 = row[k + 1];
      const std::int32_t p0 = port_[flat(e0)], s0 = starboard_[flat(e0)];
      const std::int32_t p1 = port_[flat(e1)], s1 = starboard_[flat(e1)];
      const bool zero0 = is_zero(e0), zero1 = is_zero(e1);
      if (zero0 && zero1) continue;
      if (zero0) {
        add(p0, s1, p1);
      } else if (zero1) {
        add(p0, s0, s1);
      } else {
        add(p0, s0, s1);
        add(p0, s1, p1);
      }
    }
  }

  // Drops vertices that no triangle uses (a corner of the table whose cells all lie on the
  // centreplane), keeping the order of the others.
  void compact() {
    std::vector<std::int32_t> new_index(points_.size(), -1);
    for (const Triangle& t : triangles_) {
      for (std::int32_t v : t) new_index[static_cast<std::size_t>(v)] = 0;
    }
    std::vector<Eigen::Vector3d> points;
    std::vector<Entry> entries;
    for (std::size_t v = 0; v < points_.size(); ++v) {
      if (new_index[v] < 0) continue;
      new_index[v] = static_cast<std::int32_t>(points.size());
      points.push_back(points_[v]);
      entries.push_back(entry_of_point_[v]);
    }
    for (Triangle& t : triangles_) {
      for (std::int32_t& v : t) v = new_index[static_cast<std::size_t>(v)];
    }
    points_ = std::move(points);
    entry_of_point_ = std::move(entries);
  }

  std::string entry_text(std::int32_t v) const {
    const Entry e = entry_of_point_[static_cast<std::size_t>(v)];
    return "station " + std::to_string(e.i) + " (x = " + format_number(x_[e.i]) +
           " m), waterline " + std::to_string(e.j) + " (z = " + format_number(z_[e.j]) + " m)";
  }

  // The zeros of a table can pinch the hull to a line (an edge shared by four faces) or to a
  // point (a vertex whose faces form two fans). Report those in table terms; the Hull
  // constructor then checks everything else.
  void check_manifold() const {
    std::unordered_map<std::uint64_t, int> uses;
    uses.reserve(3 * triangles_.size());
    for (const Triangle& t : triangles_) {
      for (int k = 0; k < 3; ++k) {
        std::uint64_t a = static_cast<std::uint32_t>(t[k]);
        std::uint64_t b = static_cast<std::uint32_t>(t[(k + 1) % 3]);
        if (a > b) std::swap(a, b);
        ++uses[a << 32 | b];
      }
    }
    std::uint64_t worst = 0;
    bool found = false;
    for (const auto& [key, count] : uses) {
      if (count != 2 && (!found || key < worst)) worst = key, found = true;
    }
    if (found) {
      const auto a = static_cast<std::int32_t>(worst >> 32);
      const auto b = static_cast<std::int32_t>(worst & 0xffffffffu);
      throw InputError(where_ + ": the half-breadths pinch the hull to zero width from " +
                       entry_text(a) + " to " + entry_text(b) + ", where " +
                       std::to_string(uses.at(worst)) +
                       " faces meet; expected zero half-breadths only on the keel, stem and "
                       "stern profile, not between entries with breadth on both sides");
    }
    // Link of each vertex: the edge opposite it in each of its triangles, in the triangle's
    // orientation. On a manifold surface these form one cycle.
    std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> link(points_.size());
    for (const Triangle& t : triangles_) {
      for (int k = 0; k < 3; ++k) {
        link[static_cast<std::size_t>(t[k])].emplace_back(t[(k + 1) % 3], t[(k + 2) % 3]);
      }
    }
    for (std::size_t v = 0; v < link.size(); ++v) {
      const auto& edges = link[v];
      // Walk the fan from the first link edge until it closes.
      std::size_t length = 1;
      std::size_t current = 0;
      while (length <= edges.size()) {
        const std::int32_t next_first = edges[current].second;
        const auto it = std::find_if(edges.begin(), edges.end(),
                                     [&](const auto& edge) { return edge.first == next_first; });
        if (it == edges.end() || it == edges.begin()) break;
        current = static_cast<std::size_t>(it - edges.begin());
        ++length;
      }
      if (length != edges.size()) {
        throw InputError(where_ + ": the half-breadths pinch the hull to a point at " +
                         entry_text(static_cast<std::int32_t>(v)) +
                         ": its half-breadth is zero while entries around it have breadth, so "
                         "two parts of the surface touch there; expected zero half-breadths only "
                         "on the keel, stem and stern profile");
      }
    }
  }

  const std::vector<double>& x_;
  const std::vector<double>& z_;
  const int m_, n_;
  const std::string where_;
  Eigen::MatrixXd h_;
  std::vector<std::int32_t> port_, starboard_;  // vertex of each entry, by flat(e)
  std::vector<Eigen::Vector3d> points_;
  std::vector<Entry> entry_of_point_;
  std::vector<Triangle> triangles_;
};

void check_axis(const std::string& where, const std::string& name, const std::vector<double>& v,
                const std::string& what) {
  if (v.size() < 2) {
    throw InputError(where + ": " + name + " has " + std::to_string(v.size()) +
                     " entries; expected at least 2 " + what);
  }
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string entry = name + "[" + std::to_string(k) + "] = " + format_number(v[k]);
    if (!std::isfinite(v[k])) {
      throw InputError(where + ": " + entry + " is not finite; expected finite " + what + " (m)");
    }
    if (k > 0 && !(v[k] > v[k - 1])) {
      throw InputError(where + ": " + entry + " is not greater than " + name + "[" +
                       std::to_string(k - 1) + "] = " + format_number(v[k - 1]) +
                       "; expected strictly ascending " + what);
    }
  }
}

}  // namespace

Hull offsets_hull(const std::vector<double>& stations_x, const std::vector<double>& waterlines_z,
                  const Eigen::MatrixXd& half_breadths, const std::string& source) {
  const std::string where = "offsets table '" + source + "'";
  check_axis(where, "stations_x", stations_x, "stations");
  check_axis(where, "waterlines_z", waterlines_z, "waterlines");
  const auto m = static_cast<Eigen::Index>(stations_x.size());
  const auto n = static_cast<Eigen::Index>(waterlines_z.size());
  if (half_breadths.rows() != m || half_breadths.cols() != n) {
    throw InputError(where + ": half_breadths has shape " + std::to_string(half_breadths.rows()) +
                     " × " + std::to_string(half_breadths.cols()) +
                     "; expected stations × waterlines = " + std::to_string(m) + " × " +
                     std::to_string(n));
  }
  if (static_cast<double>(m) * static_cast<double>(n) > kMaxTableEntries) {
    throw InputError(where + ": the table has " + std::to_string(m) + " × " + std::to_string(n) +
                     " entries; expected at most " + format_number(kMaxTableEntries));
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double h = half_breadths(i, j);
      if (std::isfinite(h) && h >= 0.0) continue;
      throw InputError(where + ": half_breadths[" + std::to_string(i) + "][" + std::to_string(j) +
                       "] (station x = " + format_number(stations_x[i]) + " m, waterline z = " +
                       format_number(waterlines_z[j]) + " m) = " + format_number(h) +
                       (std::isfinite(h) ? " is negative" : " is not finite") +
                       "; expected a finite half-breadth ≥ 0 (m)");
    }
  }
  return Hull(OffsetsMesher(stations_x, waterlines_z, half_breadths, where).build(), source);
}

Hull wigley_hull(double length, double breadth, double draft, double depth, int n_length,
                 int n_depth) {
  require_positive("wigley length (m)", length);
  require_positive("wigley breadth (m)", breadth);
  require_positive("wigley draft (m)", draft);
  require_positive("wigley depth (m)", depth);
  if (!(depth >= draft)) {
    throw InputError("wigley depth (m): " + format_number(depth) +
                     " must be >= draft = " + format_number(draft) + " m");
  }
  if (n_length < 2 || n_length > 10000) {
    throw InputError("wigley n_length: " + std::to_string(n_length) +
                     " must be in [2, 10000] (intervals along x)");
  }
  const bool wall_sided_part = depth > draft;
  const int min_depth = wall_sided_part ? 2 : 1;
  if (n_depth < min_depth || n_depth > 10000) {
    throw InputError("wigley n_depth: " + std::to_string(n_depth) + " must be in [" +
                     std::to_string(min_depth) + ", 10000] (intervals along z" +
                     (wall_sided_part ? ", at least one below and one above the draft)" : ")"));
  }
  // Intervals below and above T in proportion to T and D − T.
  const int n_below =
      wall_sided_part
          ? std::clamp(static_cast<int>(std::lround(n_depth * draft / depth)), 1, n_depth - 1)
          : n_depth;
  const int n_above = n_depth - n_below;

  std::vector<double> x(static_cast<std::size_t>(n_length) + 1);
  for (int i = 0; i <= n_length; ++i) x[i] = length * i / n_length;
  x.back() = length;
  std::vector<double> z;
  for (int j = 0; j < n_below; ++j) z.push_back(draft * j / n_below);
  z.push_back(draft);  // exactly T
  for (int k = 1; k < n_above; ++k) z.push_back(draft + (depth - draft) * k / n_above);
  if (n_above > 0) z.push_back(depth);

  Eigen::MatrixXd half_breadths(x.size(), z.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xi = (2.0 * x[i] - length) / length;
    for (std::size_t j = 0; j < z.size(); ++j) {
      const double zeta = z[j] <= draft ? (draft - z[j]) / draft : 0.0;
      half_breadths(i, j) = breadth / 2.0 * (1.0 - xi * xi) * (1.0 - zeta * zeta);
    }
  }
  return Hull(OffsetsMesher(x, z, half_breadths, "Hull.wigley").build(), "Hull.wigley");
}

Hull u_dock_hull(double length, double breadth, double pontoon_depth, double wall_width,
                 double wall_top, const std::vector<double>& stations) {
  require_positive("u_dock length (m)", length);
  require_positive("u_dock breadth (m)", breadth);
  require_positive("u_dock pontoon_depth (m)", pontoon_depth);
  require_positive("u_dock wall_width (m)", wall_width);
  require_finite("u_dock wall_top (m)", wall_top);
  if (!(wall_width < breadth / 2.0)) {
    throw InputError("u_dock wall_width (m): " + format_number(wall_width) +
                     " must be < breadth/2 = " + format_number(breadth / 2.0) +
                     " m (the walls would meet)");
  }
  if (!(wall_top > pontoon_depth)) {
    throw InputError("u_dock wall_top (m): " + format_number(wall_top) +
                     " must be > pontoon_depth = " + format_number(pontoon_depth) + " m");
  }
  std::vector<double> x{0.0};
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const std::string field = "u_dock stations[" + std::to_string(k) + "] (m)";
    const double s = stations[k];
    require_finite(field, s);
    if (s < 0.0 || s > length) {
      throw InputError(field + ": " + format_number(s) +
                       " must be in [0, length = " + format_number(length) + "]");
    }
    if (k > 0 && !(s > stations[k - 1])) {
      throw InputError(field + ": " + format_number(s) + " must be > stations[" +
                       std::to_string(k - 1) + "] = " + format_number(stations[k - 1]) +
                       " (strictly ascending)");
    }
    if (s > 0.0 && s < length) x.push_back(s);
  }
  x.push_back(length);

  // The section, counter-clockwise in the (y, z) plane (seen from ahead, +x).
  const double b = breadth / 2.0, w = wall_width, d = pontoon_depth, top = wall_top;
  constexpr int kCorners = 10;
  const std::array<std::array<double, 2>, kCorners> section{{
      {-b, 0.0},      // 0 starboard bilge
      {b, 0.0},       // 1 port bilge
      {b, d},         // 2 port side at deck height
      {b, top},       // 3 port wall top, outer
      {b - w, top},   // 4 port wall top, inner
      {b - w, d},     // 5 port wall foot, inner
      {-b + w, d},    // 6 starboard wall foot, inner
      {-b + w, top},  // 7 starboard wall top, inner
      {-b, top},      // 8 starboard wall top, outer
      {-b, d},        // 9 starboard side at deck height
  }};
  // The section split into triangles without T-junctions, counter-clockwise (normal +x).
  constexpr std::array<Triangle, 8> kCap{{{0, 1, 5},
                                          {1, 2, 5},
                                          {0, 5, 6},
                                          {0, 6, 9},  // pontoon
                                          {2, 3, 4},
                                          {2, 4, 5},  // port wall
                                          {6, 7, 8},
                                          {6, 8, 9}}};  // starboard wall

  std::vector<Eigen::Vector3d> points;
  for (double xs : x) {
    for (const auto& [y, z] : section) points.emplace_back(xs, y, z);
  }
  std::vector<Triangle> triangles;
  const auto stations_total = static_cast<std::int32_t>(x.size());
  for (std::int32_t s = 0; s + 1 < stations_total; ++s) {
    for (std::int32_t k = 0; k < kCorners; ++k) {
      const std::int32_t a = s * kCorners + k, b0 = s * kCorners + (k + 1) % kCorners;
      const std::int32_t a1 = a + kCorners, b1 = b0 + kCorners;
      // Outward for a counter-clockwise section: the normal of the edge a→b0 is (dz, −dy).
      triangles.push_back({a, b0, b1});
      triangles.push_back({a, b1, a1});
    }
  }
  const std::int32_t fore = (stations_total - 1) * kCorners;
  for (const Triangle& t : kCap) {
    triangles.push_back({t[0], t[2], t[1]});                       // aft end x = 0 (−x)
    triangles.push_back({fore + t[0], fore + t[1], fore + t[2]});  // fore end x = L (+x)
  }
  return Hull(mesh_of(points, triangles), "Hull.u_dock");
}

}  // namespace floatdock::geometry
