#include "floatdock/hydrostatics/dock_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace floatdock::hydrostatics {
namespace {

// Least earth height of a horizontal body-frame segment set: corners (x ∈ {0, L}) at each y.
double lowest_point(const FloatingPose& pose, double length, std::initializer_list<double> ys,
                    double z) {
  const Eigen::Matrix3d R = rotation_of(pose);
  double lowest = INFINITY;
  for (double x : {0.0, length}) {
    for (double y : ys) {
      lowest = std::min(lowest, (R * Eigen::Vector3d(x, y, z)).z() + pose.z_origin);
    }
  }
  return lowest;
}

CriterionResult check(const std::string& name, DockCondition condition, double value,
                      double limit) {
  return CriterionResult{name, condition, value, limit, value - limit, value >= limit};
}

}  // namespace

Freeboards dock_freeboards(const DockDecks& d, const FloatingPose& pose) {
  const double inner = d.breadth / 2 - d.wall_width, outer = d.breadth / 2;
  Freeboards f;
  f.pontoon_centreline = lowest_point(pose, d.length, {0.0}, d.pontoon_depth);
  f.pontoon_wing = lowest_point(pose, d.length, {-inner, inner}, d.pontoon_depth);
  f.top_deck = lowest_point(pose, d.length, {-outer, -inner, inner, outer}, d.top_deck);
  return f;
}

const char* to_string(DockCondition condition) {
  switch (condition) {
    case DockCondition::kMaximumSubmergence: return "maximum_submergence";
    case DockCondition::kBlocksJustImmersed: return "blocks_just_immersed";
    case DockCondition::kWorking: return "working";
  }
  return "unknown";
}

std::vector<CriterionResult> check_dock_criteria(const DockDecks& decks,
                                                 const std::vector<DockConditionState>& states,
                                                 const DockRuleLimits& limits) {
  std::vector<CriterionResult> results;
  for (const auto& s : states) {
    results.push_back(check("gm_t", s.condition, s.gm_t, limits.min_gm));
    results.push_back(check("gm_l", s.condition, s.gm_l, limits.min_gm));
    const Freeboards f = dock_freeboards(decks, s.pose);
    if (s.condition == DockCondition::kMaximumSubmergence) {
      results.push_back(check("freeboard_top_deck", s.condition, f.top_deck,
                              limits.min_top_deck_freeboard));
    }
    if (s.condition == DockCondition::kWorking) {
      results.push_back(check("freeboard_pontoon_cl", s.condition, f.pontoon_centreline,
                              limits.min_pontoon_freeboard_centreline));
      results.push_back(check("freeboard_pontoon_wing", s.condition, f.pontoon_wing,
                              limits.min_pontoon_freeboard_wing));
    }
  }
  return results;
}

}  // namespace floatdock::hydrostatics
