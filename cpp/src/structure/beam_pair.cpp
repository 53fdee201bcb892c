#include "floatdock/structure/beam_pair.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "floatdock/core/errors.hpp"
#include <Eigen/Dense>

namespace floatdock::structure {

using Eigen::Index;

BeamPairSolver::BeamPairSolver(const BeamSolver& a, const BeamSolver& b)
    : a_(a.model()),
      b_(b.model()),
      stiffness_a_(a.model().reduced_stiffness()),
      stiffness_b_(b.model().reduced_stiffness()),
      size_a_(a.model().reduced_size()),
      size_b_(b.model().reduced_size()),
      springs_a_(Eigen::VectorXd::Zero(a.model().node_count())),
      springs_b_(Eigen::VectorXd::Zero(b.model().node_count())),
      rhs_(Eigen::VectorXd::Zero(size_a_ + size_b_)),
      solution_(Eigen::VectorXd::Zero(size_a_ + size_b_)) {}

namespace {

void check_springs(const char* field, const Eigen::Ref<const Eigen::VectorXd>& k, Index nodes) {
  if (k.size() != nodes || !k.allFinite() || (nodes > 0 && k.minCoeff() < 0.0)) {
    throw InputError(std::string(field) + ": " + std::to_string(k.size()) +
                     " values; expected one finite value >= 0 (N/m) per node (" +
                     std::to_string(nodes) + ")");
  }
}

}  // namespace

FactorStatus BeamPairSolver::set_tangent(const Eigen::Ref<const Eigen::VectorXd>& springs_a,
                                         const Eigen::Ref<const Eigen::VectorXd>& springs_b,
                                         const std::vector<BeamLink>& links) {
  check_springs("beam pair: springs_a", springs_a, a_.node_count());
  check_springs("beam pair: springs_b", springs_b, b_.node_count());
  std::vector<std::pair<Index, Index>> pattern;
  pattern.reserve(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const BeamLink& l = links[i];
    if (l.node_a < 0 || l.node_a >= a_.node_count() || l.element_b < 0 ||
        l.element_b >= b_.element_count() || !(l.xi_b >= 0.0 && l.xi_b <= 1.0) ||
        !std::isfinite(l.stiffness) || l.stiffness < 0.0) {
      throw InputError("beam pair: link " + std::to_string(i) + ": node " +
                       std::to_string(l.node_a) + ", element " + std::to_string(l.element_b) +
                       ", xi " + format_number(l.xi_b) + ", stiffness " +
                       format_number(l.stiffness) +
                       "; expected a node of beam a, an element of beam b, xi in [0, 1] and a "
                       "stiffness >= 0 (N/m)");
    }
    pattern.emplace_back(l.node_a, l.element_b);
  }
  springs_a_ = springs_a;
  springs_b_ = springs_b;
  links_ = links;
  // The joint matrix (both triangles; the factorisation reads the lower one).
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(stiffness_a_.nonZeros() + stiffness_b_.nonZeros()) +
                  25 * links.size());
  for (int beam = 0; beam < 2; ++beam) {
    const Eigen::SparseMatrix<double>& k = beam == 0 ? stiffness_a_ : stiffness_b_;
    const Index base = beam == 0 ? 0 : size_a_;
    for (Index c = 0; c < k.outerSize(); ++c) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(k, c); it; ++it) {
        entries.emplace_back(static_cast<int>(base + it.row()), static_cast<int>(base + it.col()),
                             it.value());
      }
    }
    const BeamModel& m = beam == 0 ? a_ : b_;
    const Eigen::VectorXd& s = beam == 0 ? springs_a_ : springs_b_;
    for (Index j = 0; j < m.node_count(); ++j) {
      const Index r = m.reduced_index(2 * j);
      if (r >= 0) entries.emplace_back(static_cast<int>(base + r), static_cast<int>(base + r), s(j));
    }
  }
  group_links();
  // c = e_{w_j} on beam a, −N on the four DOFs of element e of beam b (constrained ones out).
  auto link_vector = [&](const BeamLink& l, Index dof[5], double c[5]) {
    dof[0] = a_.reduced_index(2 * l.node_a);
    c[0] = 1.0;
    const Eigen::Vector4d n = b_.shape_functions(l.element_b, l.xi_b);
    for (int m = 0; m < 4; ++m) {
      const Index r = b_.reduced_index(2 * l.element_b + m);
      dof[m + 1] = r >= 0 ? size_a_ + r : -1;
      c[m + 1] = -n(m);
    }
  };
  for (std::size_t g = 0; g + 1 < group_start_.size(); ++g) {
    const Index first = group_start_[g], size = group_start_[g + 1] - first;
    const double* inverse = inverse_.data() + inverse_start_[g];
    for (Index p = 0; p < size; ++p) {
      Index dp[5], dq[5];
      double cp[5], cq[5];
      link_vector(links_[static_cast<std::size_t>(members_[static_cast<std::size_t>(first + p)])], dp, cp);
      for (Index q = 0; q < size; ++q) {
        link_vector(links_[static_cast<std::size_t>(members_[static_cast<std::size_t>(first + q)])], dq, cq);
        const double k = inverse[p * size + q];
        for (int i = 0; i < 5; ++i) {
          for (int j = 0; j < 5; ++j) {
            if (dp[i] >= 0 && dq[j] >= 0) {
              entries.emplace_back(static_cast<int>(dp[i]), static_cast<int>(dq[j]), k * cp[i] * cq[j]);
            }
          }
        }
      }
    }
  }
  const Index n = size_a_ + size_b_;
  Eigen::SparseMatrix<double> tangent(n, n);
  tangent.setFromTriplets(entries.begin(), entries.end());
  tangent.makeCompressed();
  if (!factor_.analyzed() || pattern != pattern_) {
    factor_.analyze(tangent);
    ++analyses_;
    pattern_ = std::move(pattern);
  }
  status_ = factor_.factorize(tangent);
  ++factorizations_;
  if (status_ == FactorStatus::kSuccess) factor_.solve(rhs_, solution_);  // solve buffers now
  return status_;
}

void BeamPairSolver::solve(BeamWorkspace& wa, const Eigen::Ref<const Eigen::VectorXd>& ua,
                           BeamWorkspace& wb, const Eigen::Ref<const Eigen::VectorXd>& ub) {
  if (status_ != FactorStatus::kSuccess) {
    throw InputError(std::string("BeamPairSolver::solve: no usable factorisation (status ") +
                     to_string(status_) + "): " + factor_.message());
  }
  if (ua.size() != 2 * a_.node_count() || ub.size() != 2 * b_.node_count()) {
    throw InputError("BeamPairSolver::solve: displacements of " + std::to_string(ua.size()) +
                     " and " + std::to_string(ub.size()) + " values; expected 2 per node");
  }
  rhs_.head(size_a_) = wa.load_vector();
  rhs_.tail(size_b_) = wb.load_vector();
  // + (T − K) u: the springs' and links' share at the current displacements.
  for (Index j = 0; j < a_.node_count(); ++j) {
    const Index r = a_.reduced_index(2 * j);
    if (r >= 0) rhs_(r) += springs_a_(j) * ua(2 * j);
  }
  for (Index j = 0; j < b_.node_count(); ++j) {
    const Index r = b_.reduced_index(2 * j);
    if (r >= 0) rhs_(size_a_ + r) += springs_b_(j) * ub(2 * j);
  }
  link_forces(ua, ub, forces_);  // the links' law at u: F⁻¹ C u
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const BeamLink& l = links_[i];
    const double force = forces_(static_cast<Index>(i));
    const Index r = a_.reduced_index(2 * l.node_a);
    if (r >= 0) rhs_(r) += force;
    const Eigen::Vector4d n = b_.shape_functions(l.element_b, l.xi_b);
    for (int m = 0; m < 4; ++m) {
      const Index rb = b_.reduced_index(2 * l.element_b + m);
      if (rb >= 0) rhs_(size_a_ + rb) -= force * n(m);
    }
  }
  factor_.solve(rhs_, solution_);
  wa.reduced_solution() = solution_.head(size_a_);
  wb.reduced_solution() = solution_.tail(size_b_);
}

void BeamPairSolver::link_forces(const Eigen::Ref<const Eigen::VectorXd>& ua,
                                 const Eigen::Ref<const Eigen::VectorXd>& ub,
                                 Eigen::Ref<Eigen::VectorXd> out) {
  out.setZero();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const BeamLink& l = links_[i];
    gaps_(static_cast<Index>(i)) =
        ua(2 * l.node_a) -
        b_.shape_functions(l.element_b, l.xi_b).dot(ub.segment<4>(2 * l.element_b));
  }
  for (std::size_t g = 0; g + 1 < group_start_.size(); ++g) {
    const Index first = group_start_[g], size = group_start_[g + 1] - first;
    const double* inverse = inverse_.data() + inverse_start_[g];
    for (Index p = 0; p < size; ++p) {
      double force = 0.0;
      for (Index q = 0; q < size; ++q) {
        force += inverse[p * size + q] * gaps_(members_[static_cast<std::size_t>(first + q)]);
      }
      out(members_[static_cast<std::size_t>(first + p)]) = force;
    }
  }
}

void BeamPairSolver::group_links() {
  // Group the links (with k > 0) by their element of beam b; each group's F = diag(1/k) + G.
  const Index n = static_cast<Index>(links_.size());
  members_.clear();
  group_start_.assign(1, 0);
  inverse_start_.assign(1, 0);
  inverse_.clear();
  gaps_.setZero(n);
  forces_.setZero(n);
  std::vector<char> taken(links_.size(), 0);
  for (Index i = 0; i < n; ++i) {
    if (taken[static_cast<std::size_t>(i)] || !(links_[static_cast<std::size_t>(i)].stiffness > 0.0)) continue;
    const Index element = links_[static_cast<std::size_t>(i)].element_b;
    const Index first = static_cast<Index>(members_.size());
    for (Index j = i; j < n; ++j) {
      const BeamLink& l = links_[static_cast<std::size_t>(j)];
      if (!taken[static_cast<std::size_t>(j)] && l.element_b == element && l.stiffness > 0.0) {
        taken[static_cast<std::size_t>(j)] = 1;
        members_.push_back(j);
      }
    }
    const Index size = static_cast<Index>(members_.size()) - first;
    const SectionProperties& section = b_.sections()[static_cast<std::size_t>(element)];
    const double length = b_.element_length(element);
    const double shear = b_.theory() == BeamTheory::kEulerBernoulli
                             ? std::numeric_limits<double>::infinity()
                             : section.shear_stiffness();
    Eigen::MatrixXd f(size, size);
    for (Index p = 0; p < size; ++p) {
      const BeamLink& lp = links_[static_cast<std::size_t>(members_[static_cast<std::size_t>(first + p)])];
      for (Index q = 0; q < size; ++q) {
        const BeamLink& lq = links_[static_cast<std::size_t>(members_[static_cast<std::size_t>(first + q)])];
        // the element's deflection at p under a unit upward force at q: a link's force pushes
        // beam b up there, which opens every gap of the element by G times it
        ClampedElementDeflection g(length, section.bending_stiffness(), shear, lp.xi_b * length);
        g.add_point(lq.xi_b * length, 1.0);
        f(p, q) = g.value();
      }
      f(p, p) += 1.0 / lp.stiffness;
    }
    const Eigen::MatrixXd inverse = f.inverse();
    for (Index p = 0; p < size; ++p) {
      for (Index q = 0; q < size; ++q) inverse_.push_back(0.5 * (inverse(p, q) + inverse(q, p)));
    }
    group_start_.push_back(static_cast<Index>(members_.size()));
    inverse_start_.push_back(static_cast<Index>(inverse_.size()));
  }
}

}  // namespace floatdock::structure
