// Tests of floatdock::structure::BeamPairSolver (two beams joined by links, one factorisation).
// References: two simply supported beams joined at every node by stiff links act as one beam of
// twice the bending and shear stiffness (closed form 5 q L⁴/(384 EI) + q L²/(8 G k A)); the
// modified Newton step's fixed point does not depend on the current displacements when the
// links' forces are put into the loads (the property the two-way coupling relies on); bad links
// are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "floatdock/core/errors.hpp"
#include "floatdock/structure/beam_model.hpp"
#include "floatdock/structure/beam_pair.hpp"

namespace floatdock::structure {
namespace {

using Eigen::Index;
using Eigen::VectorXd;

SectionProperties section(double ei, double gka) {
  SectionProperties s;
  s.youngs_modulus = 2.0e11;
  s.second_moment = ei / s.youngs_modulus;
  s.shear_modulus = 8.0e10;
  s.shear_area = gka / s.shear_modulus;
  s.area = 1.0;
  s.neutral_axis_z = 0.0;
  s.section_modulus_deck = 2.0;
  s.section_modulus_bottom = 4.0;
  return s;
}

BeamModel beam(double length, Index elements, double ei, double gka) {
  return BeamModel(VectorXd::LinSpaced(elements + 1, 0.0, length), {section(ei, gka)}, VectorXd(),
                   BeamSupport::kChord);
}

// Two equal simply supported beams joined at every node: under a uniform load on one of them
// they deflect as one beam of 2 EI and 2 G k A. The links' compliance adds a relative error of
// order EI / (k L³) · (n / 100): 1e-6 here with k = 1e7 EI / L³ per link.
TEST(BeamPair, StiffLinksMakeOneBeamOfTwiceTheStiffness) {
  const double length = 100.0, ei = 1.0e12, gka = 1.0e10, q = -2.0e5;
  const Index n = 20;
  BeamSolver a(beam(length, n, ei, gka)), b(beam(length, n, ei, gka));
  BeamWorkspace wa(a.model()), wb(b.model());
  BeamPairSolver pair(a, b);
  std::vector<BeamLink> links;
  const double k = 1e7 * ei / (length * length * length);
  for (Index j = 1; j < n; ++j) links.push_back({j, j, 0.0, k});
  ASSERT_EQ(pair.set_tangent(VectorXd::Zero(n + 1), VectorXd::Zero(n + 1), links),
            FactorStatus::kSuccess);
  BeamLoads la, lb;
  la.distributed = VectorXd::Constant(n, q);
  a.prepare(la, wa);
  b.prepare(lb, wb);
  const VectorXd zero = VectorXd::Zero(2 * (n + 1));
  pair.solve(wa, zero, wb, zero);  // one step from u = 0 with the exact tangent: the solution
  a.complete(wa);
  b.complete(wb);
  const double mid = wa.result().deflection(n / 2);
  const double exact = 5.0 * q * std::pow(length, 4) / (384.0 * 2.0 * ei) +
                       q * length * length / (8.0 * 2.0 * gka);
  std::printf("[ measured ] mid deflection %.9e m, closed form %.9e m\n", mid, exact);
  EXPECT_NEAR(mid, exact, 1e-6 * std::abs(exact));
  EXPECT_NEAR(wb.result().deflection(n / 2), exact, 1e-6 * std::abs(exact));
}

// The step T u' = f(u) + (T − K) u with f(u) = f₀ − (the links' forces at u) gives the same u'
// from any u: the fixed point K u = f(u) is the linked system's solution, whatever u the step
// starts from. Links at nodes of beam b (inside an element its own bending enters the links'
// law: the next test), springs on both.
TEST(BeamPair, TheStepsFixedPointDoesNotDependOnTheStart) {
  const Index na = 12, nb = 9;
  BeamSolver a(beam(60.0, na, 8.0e11, 5.0e9)), b(beam(45.0, nb, 3.0e11, 2.0e9));
  BeamWorkspace wa(a.model()), wb(b.model());
  BeamPairSolver pair(a, b);
  const std::vector<BeamLink> links = {{3, 1, 0.0, 2.0e9}, {5, 3, 1.0, 1.0e9}, {8, 6, 0.0, 3.0e9}};
  const VectorXd sa = VectorXd::Constant(na + 1, 4.0e6), sb = VectorXd::Constant(nb + 1, 1.0e6);
  ASSERT_EQ(pair.set_tangent(sa, sb, links), FactorStatus::kSuccess);
  auto step = [&](const VectorXd& ua, const VectorXd& ub) {
    // f(u): a load on each beam, the springs' −s w at the nodes and the links' forces.
    BeamLoads la, lb;
    la.distributed = VectorXd::Constant(na, -1.0e5);
    lb.distributed = VectorXd::Constant(nb, -3.0e5);
    la.point_positions = a.model().stations();
    la.point_forces = VectorXd::Zero(na + 1);
    lb.point_positions.resize(nb + 1 + static_cast<Index>(links.size()));
    lb.point_forces.resize(nb + 1 + static_cast<Index>(links.size()));
    lb.point_positions.head(nb + 1) = b.model().stations();
    for (Index j = 0; j <= na; ++j) la.point_forces(j) = -sa(j) * ua(2 * j);
    for (Index j = 0; j <= nb; ++j) lb.point_forces(j) = -sb(j) * ub(2 * j);
    for (std::size_t i = 0; i < links.size(); ++i) {
      const BeamLink& l = links[i];
      const double gap =
          ua(2 * l.node_a) - b.model().shape_functions(l.element_b, l.xi_b).dot(ub.segment<4>(2 * l.element_b));
      la.point_forces(l.node_a) -= l.stiffness * gap;
      const auto p = static_cast<Index>(nb + 1 + static_cast<Index>(i));
      lb.point_positions(p) = b.model().stations()(l.element_b) + l.xi_b * b.model().element_length(l.element_b);
      lb.point_forces(p) = l.stiffness * gap;
    }
    a.prepare(la, wa);
    b.prepare(lb, wb);
    pair.solve(wa, ua, wb, ub);
    a.complete(wa);
    b.complete(wb);
    return std::make_pair(VectorXd(wa.displacement()), VectorXd(wb.displacement()));
  };
  const auto [a0, b0] = step(VectorXd::Zero(2 * (na + 1)), VectorXd::Zero(2 * (nb + 1)));
  VectorXd ua = VectorXd::Random(2 * (na + 1)) * 0.05, ub = VectorXd::Random(2 * (nb + 1)) * 0.05;
  ua(0) = ua(2 * na) = ub(0) = ub(2 * nb) = 0.0;  // the chord supports
  const auto [a1, b1] = step(ua, ub);
  const double scale = std::max(a0.cwiseAbs().maxCoeff(), b0.cwiseAbs().maxCoeff());
  const double error = std::max((a1 - a0).cwiseAbs().maxCoeff(), (b1 - b0).cwiseAbs().maxCoeff());
  std::printf("[ measured ] fixed point from two starts: %.3e of the deflection\n", error / scale);
  EXPECT_LT(error, 1e-9 * scale);
}

// A link inside an element: beam a (simply supported, centre load P) joined at its centre node
// to beam b at s = 0.3 l_b of its single element. Beam b is then a spring 1 / g_b(s) behind the
// link's k, g_b the simply supported Timoshenko beam's flexibility there,
// a² b² / (3 E I l) + a b / (l G k A); beam a's centre stiffness is 1 / (l³/(48 E I) + l/(4 G k A)).
// One step from u = 0 with the exact tangent solves the linear system: the centre deflection is
// P / (K_a + 1 / (1/k + g_b)) to rounding.
TEST(BeamPair, ALinkInsideAnElementActsInSeriesWithItsBending) {
  const double la = 40.0, lb = 20.0, ei_a = 5.0e11, gka_a = 4.0e9, ei_b = 2.0e11, gka_b = 1.0e9;
  const double k = 2.0e9, p = -1.0e6, s = 0.3 * lb;
  BeamSolver a(beam(la, 2, ei_a, gka_a)), b(beam(lb, 1, ei_b, gka_b));
  BeamWorkspace wa(a.model()), wb(b.model());
  BeamPairSolver pair(a, b);
  ASSERT_EQ(pair.set_tangent(VectorXd::Zero(3), VectorXd::Zero(2), {{1, 0, s / lb, k}}),
            FactorStatus::kSuccess);
  BeamLoads loads_a = BeamLoads(), loads_b = BeamLoads();
  loads_a.point_positions = VectorXd::Constant(1, la / 2);
  loads_a.point_forces = VectorXd::Constant(1, p);
  a.prepare(loads_a, wa);
  b.prepare(loads_b, wb);
  pair.solve(wa, VectorXd::Zero(6), wb, VectorXd::Zero(4));
  a.complete(wa);
  const double ka = 1.0 / (la * la * la / (48.0 * ei_a) + la / (4.0 * gka_a));
  const double gb = s * s * (lb - s) * (lb - s) / (3.0 * ei_b * lb) + s * (lb - s) / (lb * gka_b);
  const double exact = p / (ka + 1.0 / (1.0 / k + gb));
  std::printf("[ measured ] centre deflection %.9e m, closed form %.9e m (g_b k = %.2f)\n",
              wa.result().deflection(1), exact, gb * k);
  EXPECT_NEAR(wa.result().deflection(1), exact, 1e-9 * std::abs(exact));
}

TEST(BeamPair, RefusesBadLinksAndSprings) {
  BeamSolver a(beam(10.0, 4, 1e9, 1e9)), b(beam(10.0, 4, 1e9, 1e9));
  BeamPairSolver pair(a, b);
  const VectorXd zero = VectorXd::Zero(5);
  EXPECT_THROW(pair.set_tangent(zero, zero, {{7, 0, 0.5, 1e6}}), InputError);
  EXPECT_THROW(pair.set_tangent(zero, zero, {{1, 4, 0.5, 1e6}}), InputError);
  EXPECT_THROW(pair.set_tangent(zero, zero, {{1, 1, 1.5, 1e6}}), InputError);
  EXPECT_THROW(pair.set_tangent(zero, zero, {{1, 1, 0.5, -1.0}}), InputError);
  EXPECT_THROW(pair.set_tangent(VectorXd::Constant(5, -1.0), zero, {}), InputError);
  EXPECT_THROW(pair.set_tangent(VectorXd::Zero(3), zero, {}), InputError);
  BeamWorkspace wa(a.model()), wb(b.model());
  const VectorXd u = VectorXd::Zero(10);
  EXPECT_THROW(pair.solve(wa, u, wb, u), InputError);  // no factorisation yet
}

// Inside a loaded element the deflection is the shape functions' interpolation of the nodal
// values (exact at the nodes) plus the clamped element's own bending: on a 3-element beam that
// sum matches a 240-element beam (nodally exact too) at points inside the elements, for a
// uniform, a linear and two point loads in one element and a shear-dominated section
// (Φ ≈ 80, as a ship's hull girder on 5 m elements); also Euler–Bernoulli. Only rounding is
// left: the fine beam's stiffness has a condition number of order n⁴ ≈ 3e9 without shear
// (Euler–Bernoulli), so 1e-8 of the deflection (measured 2e-13 Timoshenko, 2e-9 E–B).
TEST(ClampedElementDeflection, CompletesTheInterpolationInsideLoadedElements) {
  for (BeamTheory theory : {BeamTheory::kTimoshenko, BeamTheory::kEulerBernoulli}) {
    const double length = 15.0, ei = 2.4e12, gka = 1.4e10;
    auto make = [&](Index n) {
      return BeamModel(VectorXd::LinSpaced(n + 1, 0.0, length), {section(ei, gka)}, VectorXd(),
                       BeamSupport::kChord, theory);
    };
    BeamSolver coarse(make(3)), fine(make(240));
    BeamWorkspace wc(coarse.model()), wf(fine.model());
    auto loads_for = [&](Index n) {
      // q + s (x − the 5 m element's middle) on each 5 m third, on any mesh that refines it
      BeamLoads l;
      l.distributed.resize(n);
      l.distributed_slope = VectorXd::Constant(n, 2.0e4);
      for (Index e = 0; e < n; ++e) {
        const double middle = (static_cast<double>(e) + 0.5) * length / static_cast<double>(n);
        const double coarse_middle = 5.0 * std::floor(middle / 5.0) + 2.5;
        l.distributed(e) = -7.0e5 + 2.0e4 * (middle - coarse_middle);
      }
      l.point_positions = (VectorXd(2) << 6.25, 8.875).finished();  // at fine nodes
      l.point_forces = (VectorXd(2) << 5.0e5, 1.2e6).finished();
      return l;
    };
    const BeamLoads lc = loads_for(3), lf = loads_for(240);
    coarse.solve(lc, wc);
    fine.solve(lf, wf);
    double worst = 0.0;
    const double scale = wf.result().deflection.cwiseAbs().maxCoeff();
    for (double x : {1.0, 5.5, 6.25, 7.5, 8.875, 9.75, 14.0}) {  // fine nodes
      const Index e = std::min<Index>(static_cast<Index>(x / 5.0), 2);
      const double xi = (x - 5.0 * static_cast<double>(e)) / 5.0;
      const double homogeneous =
          coarse.model().shape_functions(e, xi).dot(wc.displacement().segment<4>(2 * e));
      ClampedElementDeflection own(
          5.0, ei, theory == BeamTheory::kEulerBernoulli ? INFINITY : gka, xi * 5.0);
      own.add_uniform(-7.0e5);
      // the slope part about the element's middle: the beam's about each element's middle too
      own.add_slope(2.0e4);
      for (auto [p, f] : {std::pair{6.25, 5.0e5}, std::pair{8.875, 1.2e6}}) {
        if (p > 5.0 * static_cast<double>(e) && p < 5.0 * static_cast<double>(e + 1)) {
          own.add_point(p - 5.0 * static_cast<double>(e), f);
        }
      }
      const Index j = static_cast<Index>(std::lround(x / length * 240.0));
      worst = std::max(worst, std::abs(homogeneous + own.value() - wf.result().deflection(j)));
    }
    std::printf("[ measured ] %s: interpolation + own bending vs 240 elements %.3e of max |w|\n",
                to_string(theory), worst / scale);
    EXPECT_LT(worst, 1e-8 * scale);
  }
}

}  // namespace
}  // namespace floatdock::structure
