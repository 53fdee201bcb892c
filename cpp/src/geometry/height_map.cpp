#include "floatdock/geometry/height_map.hpp"

#include <algorithm>
#include <cmath>

#include "cgal_adapter.hpp"
#include "floatdock/core/errors.hpp"

namespace floatdock::geometry {
namespace {

void require_ascending(const std::string& name, const std::vector<double>& v) {
  if (v.empty()) throw InputError("height map " + name + ": expected at least one value");
  for (std::size_t i = 0; i < v.size(); ++i) {
    require_finite("height map " + name + "[" + std::to_string(i) + "]", v[i]);
    if (i > 0 && !(v[i] > v[i - 1])) {
      throw InputError("height map " + name + ": " + format_number(v[i]) + " at index " +
                       std::to_string(i) + " is not greater than the previous value");
    }
  }
}

// Index i with v[i] ≤ q ≤ v[i+1] and the fraction, or false outside.
bool bracket(const std::vector<double>& v, double q, std::size_t& i, double& f) {
  if (!(q >= v.front() && q <= v.back())) return false;
  if (v.size() == 1) {
    i = 0;
    f = 0.0;
    return true;
  }
  i = static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), q) - v.begin());
  i = std::min(std::max<std::size_t>(i, 1), v.size() - 1) - 1;
  f = (q - v[i]) / (v[i + 1] - v[i]);
  return true;
}

}  // namespace

HeightMap::HeightMap(std::vector<double> x, std::vector<double> y, Eigen::MatrixXd z_bottom)
    : x_(std::move(x)), y_(std::move(y)), z_bottom_(std::move(z_bottom)) {
  require_ascending("x", x_);
  require_ascending("y", y_);
  if (z_bottom_.rows() != static_cast<Eigen::Index>(x_.size()) ||
      z_bottom_.cols() != static_cast<Eigen::Index>(y_.size())) {
    throw InputError("height map: z_bottom must have shape (len(x), len(y))");
  }
}

double HeightMap::height_at(double x, double y) const {
  std::size_t i = 0, j = 0;
  double fx = 0.0, fy = 0.0;
  if (!bracket(x_, x, i, fx) || !bracket(y_, y, j, fy)) return NAN;
  const std::size_t i1 = std::min(i + 1, x_.size() - 1), j1 = std::min(j + 1, y_.size() - 1);
  const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
  const auto ii1 = static_cast<Eigen::Index>(i1), jj1 = static_cast<Eigen::Index>(j1);
  return (1 - fx) * (1 - fy) * z_bottom_(ii, jj) + fx * (1 - fy) * z_bottom_(ii1, jj) +
         (1 - fx) * fy * z_bottom_(ii, jj1) + fx * fy * z_bottom_(ii1, jj1);
}

HeightMap hull_bottom_height_map(const Hull& hull, const std::vector<double>& x,
                                 const std::vector<double>& y) {
  require_ascending("x", x);
  require_ascending("y", y);
  std::vector<Eigen::Vector2d> points;
  points.reserve(x.size() * y.size());
  for (double xi : x) {
    for (double yj : y) points.emplace_back(xi, yj);
  }
  const std::vector<double> z = cgal_adapter::lowest_vertical_hits(hull.mesh(), points);
  Eigen::MatrixXd grid(static_cast<Eigen::Index>(x.size()), static_cast<Eigen::Index>(y.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < y.size(); ++j) {
      grid(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = z[i * y.size() + j];
    }
  }
  return HeightMap(x, y, std::move(grid));
}

}  // namespace floatdock::geometry
