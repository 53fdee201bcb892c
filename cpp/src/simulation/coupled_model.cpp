#include "floatdock/simulation/coupled_model.hpp"

#include <cmath>
#include <string>

#include "floatdock/core/errors.hpp"

namespace floatdock::simulation {

namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw InputError("coupled model: " + message);
}

}  // namespace

void validate_coupled_model(const CoupledModel& model) {
  model.environment.validate();
  model.dock.mass.validate();
  require(!model.dock.sections.slabs.empty(), "dock hull sections: no slab; expected at least one");
  const hydrostatics::DockDecks& d = model.decks;
  require(std::isfinite(d.length) && d.length > 0.0,
          "decks.length " + number(d.length) + " m; expected a positive length");
  require(std::isfinite(d.breadth) && d.breadth > 0.0,
          "decks.breadth " + number(d.breadth) + " m; expected a positive length");
  require(std::isfinite(d.pontoon_depth) && d.pontoon_depth > 0.0,
          "decks.pontoon_depth " + number(d.pontoon_depth) + " m; expected a positive height");
  require(std::isfinite(d.wall_width) && d.wall_width >= 0.0 && 2.0 * d.wall_width < d.breadth,
          "decks.wall_width " + number(d.wall_width) + " m; expected in [0, breadth/2)");
  require(std::isfinite(d.top_deck) && d.top_deck > d.pontoon_depth,
          "decks.top_deck " + number(d.top_deck) + " m; expected a height above the pontoon deck " +
              number(d.pontoon_depth) + " m");
  const auto& net = model.network;
  require(static_cast<int>(model.boundaries.size()) == net.boundary_count(),
          std::to_string(model.boundaries.size()) + " boundary bindings for " +
              std::to_string(net.boundary_count()) + " boundary nodes; expected one per node");
  for (int b = 0; b < net.boundary_count(); ++b) {
    const BoundaryBinding& binding = model.boundaries[static_cast<std::size_t>(b)];
    const std::string& name = net.node_names[static_cast<std::size_t>(net.boundary_nodes[b])];
    const hydraulics::NodeKind kind = net.node_kinds[static_cast<std::size_t>(net.boundary_nodes[b])];
    if (kind == hydraulics::NodeKind::kTank) {
      require(binding.kind == BoundaryKind::kTank && binding.tank >= 0 &&
                  binding.tank < static_cast<int>(model.tanks.size()),
              "node '" + name + "' is a tank node; expected a binding to a tank index in [0, " +
                  std::to_string(model.tanks.size()) + ")");
    } else {
      require(binding.kind != BoundaryKind::kTank,
              "node '" + name + "' is not a tank node but is bound to a tank");
      require(binding.p_DN_D.allFinite(), "node '" + name + "': position is not finite");
    }
  }
  require(static_cast<int>(model.valve_rate.size()) == net.valve_count(),
          std::to_string(model.valve_rate.size()) + " valve rates for " +
              std::to_string(net.valve_count()) + " valves; expected one per valve");
  for (std::size_t v = 0; v < model.valve_rate.size(); ++v) {
    require(std::isfinite(model.valve_rate[v]) && model.valve_rate[v] > 0.0,
            "valve '" + net.link_names[static_cast<std::size_t>(net.valve_links[v])] +
                "': actuator rate " + number(model.valve_rate[v]) +
                " rad/s; expected a positive rate");
  }
  auto check_damping = [](const FloatingBodyModel& body, const char* who) {
    for (int i = 0; i < 6; ++i) {
      const double z = body.damping_ratio[i];
      require(std::isfinite(z) && z >= 0.0 && z <= 2.0,
              std::string(who) + " damping_ratio[" + std::to_string(i) + "] " + number(z) +
                  "; expected in [0, 2]");
    }
  };
  check_damping(model.dock, "dock");
  if (model.vessel) {
    model.vessel->body.mass.validate();
    require(!model.vessel->body.sections.slabs.empty(),
            "vessel hull sections: no slab; expected at least one");
    check_damping(model.vessel->body, "vessel");
    require(model.blocks.blocks.empty() || model.vessel->bottom.has_value(),
            "the vessel has no hull-bottom height map; the docking blocks need it");
  } else {
    require(model.vessel_links.ropes.empty() && model.vessel_links.fenders.empty(),
            "ropes or fenders given without a vessel");
  }
  require(std::isfinite(model.tank_cutoff_fraction) && model.tank_cutoff_fraction > 0.0 &&
              model.tank_cutoff_fraction < 0.05,
          "tank_cutoff_fraction " + number(model.tank_cutoff_fraction) + "; expected in (0, 0.05)");
  require(std::isfinite(model.sea_chest_band) && model.sea_chest_band > 0.0,
          "sea_chest_band " + number(model.sea_chest_band) + " m; expected > 0");
  require(std::isfinite(model.valve_band) && model.valve_band > 0.0,
          "valve_band " + number(model.valve_band) + " rad; expected > 0");
  require(std::isfinite(model.valve_seal_angle) && model.valve_seal_angle >= 0.0 &&
              model.valve_seal_angle < 0.2,
          "valve_seal_angle " + number(model.valve_seal_angle) + " rad; expected in [0, 0.2)");
  for (std::size_t i = 0; i < model.cranes.size(); ++i) {
    const RailCrane& c = model.cranes[i];
    const std::string who = "crane '" + c.name + "': ";
    require(!c.name.empty(), "crane " + std::to_string(i) + ": empty name; expected a name");
    for (std::size_t j = 0; j < i; ++j) {
      require(model.cranes[j].name != c.name, who + "the name is used twice; expected unique names");
    }
    require(std::isfinite(c.mass) && c.mass > 0.0,
            who + "mass " + number(c.mass) + " kg; expected a positive mass");
    require(c.p_DC_D.allFinite(), who + "position is not finite");
    require(std::isfinite(c.x_min) && std::isfinite(c.x_max) && c.x_min < c.x_max,
            who + "rail [" + number(c.x_min) + ", " + number(c.x_max) +
                "] m; expected x_min < x_max");
    require(c.p_DC_D.x() >= c.x_min && c.p_DC_D.x() <= c.x_max,
            who + "x = " + number(c.p_DC_D.x()) + " m; expected on its rail [" + number(c.x_min) +
                ", " + number(c.x_max) + "] m");
    require(std::isfinite(c.rolling_resistance) && c.rolling_resistance >= 0.0 &&
                c.rolling_resistance <= 0.5,
            who + "rolling_resistance " + number(c.rolling_resistance) + "; expected in [0, 0.5]");
    require(std::isfinite(c.travel_speed) && c.travel_speed > 0.0,
            who + "travel_speed " + number(c.travel_speed) + " m/s; expected > 0");
    require(std::isfinite(c.acceleration) && c.acceleration > 0.0,
            who + "acceleration " + number(c.acceleration) + " m/s²; expected > 0");
    require(std::isfinite(c.buffer_period) && c.buffer_period > 0.0,
            who + "buffer_period " + number(c.buffer_period) + " s; expected > 0");
    require(std::isfinite(c.buffer_damping_ratio) && c.buffer_damping_ratio >= 0.0 &&
                c.buffer_damping_ratio <= 2.0,
            who + "buffer_damping_ratio " + number(c.buffer_damping_ratio) +
                "; expected in [0, 2]");
  }
  if (model.slide_off) {
    const SlideOffCheck& c = *model.slide_off;
    require(model.vessel.has_value(), "slide_off: the model has no vessel; expected none");
    require(std::isfinite(c.lcg), "slide_off.lcg " + number(c.lcg) + " m; expected finite");
    require(std::isfinite(c.limit) && c.limit > 0.0,
            "slide_off.limit " + number(c.limit) + " m; expected > 0");
    require(std::isfinite(c.resting_fraction) && c.resting_fraction > 0.0 &&
                c.resting_fraction <= 1.0,
            "slide_off.resting_fraction " + number(c.resting_fraction) + "; expected in (0, 1]");
    require(std::isfinite(c.sliding_speed) && c.sliding_speed > 0.0,
            "slide_off.sliding_speed " + number(c.sliding_speed) + " m/s; expected > 0");
  }
  if (model.girder && model.girder->coupling != GirderCoupling::kNone) {
    const GirderModel& girder = *model.girder;
    const auto& x = model.dock.sections.stations;
    const auto elements = static_cast<Eigen::Index>(x.size()) - 1;
    require(girder.lightship_mass_per_length.size() == elements,
            "girder.lightship_mass_per_length: " +
                std::to_string(girder.lightship_mass_per_length.size()) +
                " entries; expected one per slab (" + std::to_string(elements) + ")");
    double mass = girder.point_mass.sum();
    for (Eigen::Index e = 0; e < elements; ++e) {
      mass += girder.lightship_mass_per_length(e) * (x[static_cast<std::size_t>(e) + 1] -
                                                    x[static_cast<std::size_t>(e)]);
    }
    const double lightship = model.dock.mass.mass;
    require(std::abs(mass - lightship) <= 1e-6 * lightship,
            "girder: lightship distribution and point masses add up to " +
                std::to_string(mass) + " kg; expected the dock's lightship mass " +
                std::to_string(lightship) + " kg");
  }
  if (model.vessel && model.vessel->girder) {
    const GirderModel& girder = *model.vessel->girder;
    require(model.girder && model.girder->coupling != GirderCoupling::kNone,
            "vessel.girder: the dock has no girder; expected the vessel's hull girder only "
            "with the dock's (it takes the dock girder's coupling)");
    const auto& x = model.vessel->body.sections.stations;
    const auto elements = static_cast<Eigen::Index>(x.size()) - 1;
    require(girder.lightship_mass_per_length.size() == elements,
            "vessel.girder.lightship_mass_per_length: " +
                std::to_string(girder.lightship_mass_per_length.size()) +
                " entries; expected one per slab of the vessel (" + std::to_string(elements) + ")");
    require(girder.point_mass.size() == 0,
            "vessel.girder.point_mass: expected none (the mass per length holds the vessel's mass)");
    double mass = 0.0;
    for (Eigen::Index e = 0; e < elements; ++e) {
      mass += girder.lightship_mass_per_length(e) * (x[static_cast<std::size_t>(e) + 1] -
                                                    x[static_cast<std::size_t>(e)]);
    }
    const double total = model.vessel->body.mass.mass;
    require(std::abs(mass - total) <= 1e-6 * total,
            "vessel.girder: the mass per length adds up to " + std::to_string(mass) +
                " kg; expected the vessel's mass " + std::to_string(total) + " kg");
  }
}

}  // namespace floatdock::simulation
