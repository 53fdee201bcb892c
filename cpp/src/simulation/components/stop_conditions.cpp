#include "floatdock/simulation/components/stop_conditions.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "floatdock/core/errors.hpp"
#include "floatdock/simulation/components/floating_body_component.hpp"

namespace floatdock::simulation {

void StopConditions::set(std::vector<StopCondition> conditions) {
  if (static_cast<int>(conditions.size()) > kMaxStopConditions) {
    throw InputError("stop conditions: " + std::to_string(conditions.size()) +
                     " given; expected at most " + std::to_string(kMaxStopConditions));
  }
  for (const auto& c : conditions) {
    if (!std::isfinite(c.value)) throw InputError("stop condition: value is not finite");
  }
  stops_ = std::move(conditions);
}

bool StopConditions::watches_blocks() const {
  for (const auto& s : stops_) {
    if (s.quantity == StopQuantity::kBlockLoadFraction) return true;
  }
  return false;
}

void StopConditions::roots(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                           Eigen::Ref<Eigen::VectorXd> g) {
  for (int s = 0; s < kMaxStopConditions; ++s) g[s] = 1.0;  // unused slots
  if (stops_.empty()) return;
  const DockReadings p = read_dock(model_, y, c.layout.position);
  for (std::size_t s = 0; s < stops_.size(); ++s) {
    double value = 0.0;
    switch (stops_[s].quantity) {
      case StopQuantity::kDraftMid: value = p.draft_mid; break;
      case StopQuantity::kDraftAft: value = p.draft_aft; break;
      case StopQuantity::kDraftFwd: value = p.draft_fwd; break;
      case StopQuantity::kHeel: value = p.heel; break;
      case StopQuantity::kTrim: value = p.trim; break;
      case StopQuantity::kPontoonFreeboard: value = p.pontoon_cl; break;
      case StopQuantity::kBlockLoadFraction:
        value = c.blocks != nullptr ? c.blocks->load_fraction(c, y) : 0.0;
        break;
    }
    g[static_cast<Eigen::Index>(s)] = value - stops_[s].value;
  }
}

std::vector<double> StopConditions::save() const {
  std::vector<double> out;
  for (const auto& s : stops_) {
    out.push_back(static_cast<double>(s.quantity));
    out.push_back(s.value);
  }
  return out;
}

void StopConditions::restore(const std::vector<double>& values) {
  if (values.size() % 2 != 0) {
    throw InputError("saved stop conditions: " + std::to_string(values.size()) +
                     " values; expected a quantity and a value per condition");
  }
  std::vector<StopCondition> stops;
  for (std::size_t i = 0; i < values.size(); i += 2) {
    const double q = values[i];
    if (!(q >= 0.0 && q <= static_cast<double>(StopQuantity::kBlockLoadFraction) &&
          q == std::floor(q))) {
      throw InputError("saved stop conditions: quantity " + std::to_string(q) + " unknown");
    }
    stops.push_back({static_cast<StopQuantity>(static_cast<int>(q)), values[i + 1]});
  }
  set(std::move(stops));
}

}  // namespace floatdock::simulation
