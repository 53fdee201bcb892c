#include "floatdock/hydraulics/pipe_network.hpp"

// Building the network model from its description: validation, the links' precomputed laws
// (pipe_network.hpp), the entrance and exit losses at the boundary nodes, the pumps' limits,
// and the Jacobian patterns. The evaluation of the rows is in pipe_network.cpp.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace floatdock::hydraulics {
namespace {

constexpr double kPi = 3.141592653589793;

const char* kind_name(LinkKind kind) {
  switch (kind) {
    case LinkKind::kPipe: return "pipe";
    case LinkKind::kValve: return "valve";
    case LinkKind::kCheckValve: return "check valve";
    case LinkKind::kPump: return "pump";
    case LinkKind::kOrifice: return "orifice";
  }
  return "link";
}

[[noreturn]] void fail_link(const LinkSpec& link, const std::string& field,
                            const std::string& what) {
  throw InputError(std::string(kind_name(link.kind)) + " '" + link.name + "': " + field + " " +
                   what);
}

void require_link_positive(const LinkSpec& link, const char* field, double value,
                           const char* unit) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    fail_link(link, field, format_number(value) + " " + unit + "; expected a positive number");
  }
}

void require_link_nonnegative(const LinkSpec& link, const char* field, double value,
                              const char* unit) {
  if (!std::isfinite(value) || value < 0.0) {
    fail_link(link, field,
              format_number(value) + " " + unit + "; expected a nonnegative number");
  }
}

void require_option_positive(const char* field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InputError(std::string("network options: ") + field + " " + format_number(value) +
                     "; expected a positive number");
  }
}

}  // namespace

int PipeNetwork::node_index(const std::string& name) const {
  const auto it = std::find(node_names.begin(), node_names.end(), name);
  if (it == node_names.end()) throw InputError("no node named '" + name + "'");
  return static_cast<int>(it - node_names.begin());
}

int PipeNetwork::link_index(const std::string& name) const {
  const auto it = std::find(link_names.begin(), link_names.end(), name);
  if (it == link_names.end()) throw InputError("no link named '" + name + "'");
  return static_cast<int>(it - link_names.begin());
}
PipeNetwork build_pipe_network(const NetworkSpec& spec) {
  const NetworkOptions& o = spec.options;
  require_option_positive("kinematic_viscosity", o.kinematic_viscosity);
  require_option_positive("g", o.g);
  require_option_positive("regularisation_velocity", o.regularisation_velocity);
  require_option_positive("pump_regularisation_fraction", o.pump_regularisation_fraction);
  require_option_positive("check_valve_band", o.check_valve_band);
  require_option_positive("gate_band", o.gate_band);
  require_option_positive("closed_link_conductance", o.closed_link_conductance);
  require_option_positive("density", o.density);
  require_option_positive("atmospheric_pressure", o.atmospheric_pressure);
  require_option_positive("limit_band", o.limit_band);
  if (!std::isfinite(o.vapour_pressure) || o.vapour_pressure < 0.0 ||
      !(o.vapour_pressure < o.atmospheric_pressure)) {
    throw InputError("network options: vapour_pressure " + format_number(o.vapour_pressure) +
                     " Pa; expected a value in [0, atmospheric_pressure)");
  }
  if (spec.nodes.size() < 2) {
    throw InputError("network: " + std::to_string(spec.nodes.size()) +
                     " nodes; expected at least 2");
  }
  if (spec.links.empty()) throw InputError("network: no links; expected at least 1");

  PipeNetwork net;
  net.options = o;
  std::unordered_map<std::string, int> node_of;
  std::unordered_map<std::string, std::string> owner;  // name -> "node" / "link"
  for (const NodeSpec& node : spec.nodes) {
    if (node.name.empty()) throw InputError("network: a node has an empty name");
    if (owner.count(node.name)) {
      throw InputError("node '" + node.name + "': name also used by another " +
                       owner[node.name] + "; expected names unique among nodes and links");
    }
    owner[node.name] = "node";
    node_of[node.name] = static_cast<int>(net.node_names.size());
    net.node_names.push_back(node.name);
    net.node_kinds.push_back(node.kind);
    if (node.kind == NodeKind::kJunction) {
      net.node_unknown.push_back(static_cast<int>(net.junction_nodes.size()));
      net.junction_nodes.push_back(static_cast<int>(net.node_names.size()) - 1);
    } else {
      for (const auto& [field, value] :
           {std::pair<const char*, double>{"entrance_loss_coefficient",
                                           node.entrance_loss_coefficient},
            std::pair<const char*, double>{"exit_loss_coefficient", node.exit_loss_coefficient}}) {
        if (!std::isfinite(value) || value < 0.0) {
          throw InputError("node '" + node.name + "': " + field + " " + format_number(value) +
                           "; expected a nonnegative loss coefficient K");
        }
      }
      net.node_unknown.push_back(static_cast<int>(net.boundary_nodes.size()));
      net.boundary_nodes.push_back(static_cast<int>(net.node_names.size()) - 1);
      net.boundary_entrance_loss.push_back(node.entrance_loss_coefficient);
      net.boundary_exit_loss.push_back(node.exit_loss_coefficient);
    }
  }
  if (net.boundary_nodes.empty()) {
    throw InputError(
        "network: no tank, sea chest or outlet node; expected at least one boundary node (given "
        "head)");
  }

  std::vector<int> degree(spec.nodes.size(), 0);
  for (const LinkSpec& s : spec.links) {
    if (s.name.empty()) throw InputError("network: a link has an empty name");
    if (owner.count(s.name)) {
      throw InputError(std::string(kind_name(s.kind)) + " '" + s.name +
                       "': name also used by another " + owner[s.name] +
                       "; expected names unique among nodes and links");
    }
    owner[s.name] = "link";
    for (const auto* end : {&s.from, &s.to}) {
      if (!node_of.count(*end)) {
        fail_link(s, end == &s.from ? "from" : "to",
                  "'" + *end + "' is not a node; expected the name of a network node");
      }
    }
    if (s.from == s.to) fail_link(s, "to", "'" + s.to + "' equals from; expected two nodes");
    LinkModel link;
    link.kind = s.kind;
    link.from = node_of[s.from];
    link.to = node_of[s.to];
    ++degree[link.from];
    ++degree[link.to];
    const int index = static_cast<int>(net.links.size());
    const double two_g = 2.0 * o.g;
    switch (s.kind) {
      case LinkKind::kPipe: {
        require_link_positive(s, "diameter", s.diameter, "m");
        require_link_positive(s, "length", s.length, "m");
        require_link_nonnegative(s, "roughness", s.roughness, "m");
        require_link_nonnegative(s, "loss_coefficient", s.loss_coefficient, "");
        link.area = 0.25 * kPi * s.diameter * s.diameter;
        const double nu_a_d = o.kinematic_viscosity * link.area / s.diameter;
        link.friction_coefficient =
            (s.length / s.diameter) / (two_g * link.area * link.area) * nu_a_d * nu_a_d;
        link.reynolds_per_flow = 1.0 / nu_a_d;
        link.relative_roughness = s.roughness / s.diameter;
        link.minor_resistance = s.loss_coefficient / (two_g * link.area * link.area);
        link.q_epsilon = o.regularisation_velocity * link.area;
        link.leak_factor = o.closed_link_conductance *
                           (link.friction_coefficient * 64.0 * link.reynolds_per_flow +
                            link.minor_resistance * link.q_epsilon);
        break;
      }
      case LinkKind::kValve: {
        require_link_positive(s, "diameter", s.diameter, "m");
        const auto& th = s.valve_opening;
        const auto& k = s.valve_loss_coefficient;
        if (th.empty() || th.size() != k.size()) {
          fail_link(s, "valve table",
                    "has " + std::to_string(th.size()) + " openings and " +
                        std::to_string(k.size()) +
                        " loss coefficients; expected the same number, at least 1");
        }
        for (std::size_t i = 0; i < th.size(); ++i) {
          if (!std::isfinite(th[i]) || th[i] < 0.0 || th[i] > 0.5 * kPi + 1e-12 ||
              (i > 0 && !(th[i] > th[i - 1]))) {
            fail_link(s, "valve_opening",
                      "[" + std::to_string(i) + "] " + format_number(th[i]) +
                          " rad; expected increasing openings in [0, π/2]");
          }
          if (!std::isfinite(k[i]) || !(k[i] > 0.0) || (i > 0 && k[i] > k[i - 1])) {
            fail_link(s, "valve_loss_coefficient",
                      "[" + std::to_string(i) + "] " + format_number(k[i]) +
                          "; expected positive values that do not increase as the valve opens");
          }
        }
        if (th.back() < 0.5 * kPi - 1e-9) {
          fail_link(s, "valve_opening",
                    "ends at " + format_number(th.back() * 180.0 / kPi) +
                        " deg; expected the table to reach 90 deg (fully open): K above the "
                        "last opening is not extrapolated");
        }
        link.area = 0.25 * kPi * s.diameter * s.diameter;
        link.minor_resistance = k.back() / (two_g * link.area * link.area);
        link.q_epsilon = o.regularisation_velocity * link.area;
        link.leak_factor = o.closed_link_conductance * link.minor_resistance * link.q_epsilon;
        link.kind_index = net.valve_count();
        link.table_begin = static_cast<int>(net.valve_table_opening.size());
        for (std::size_t i = 0; i < th.size(); ++i) {
          net.valve_table_opening.push_back(th[i]);
          net.valve_table_kappa.push_back(k.back() / k[i]);
        }
        link.table_end = static_cast<int>(net.valve_table_opening.size());
        net.valve_links.push_back(index);
        break;
      }
      case LinkKind::kCheckValve: {
        require_link_positive(s, "diameter", s.diameter, "m");
        if (!std::isfinite(s.loss_coefficient) || !(s.loss_coefficient > 0.0)) {
          fail_link(s, "loss_coefficient",
                    format_number(s.loss_coefficient) +
                        "; expected a positive K (the open valve's loss: about 1.2 for a DN500 "
                        "swing check valve, K = 100 f_T in Crane TP-410)");
        }
        link.area = 0.25 * kPi * s.diameter * s.diameter;
        link.minor_resistance = s.loss_coefficient / (two_g * link.area * link.area);
        link.q_epsilon = o.regularisation_velocity * link.area;
        link.leak_factor = o.closed_link_conductance * link.minor_resistance * link.q_epsilon;
        break;
      }
      case LinkKind::kPump: {
        require_link_positive(s, "shutoff_head", s.shutoff_head, "m");
        require_link_positive(s, "rated_flow", s.rated_flow, "m³/s");
        const double max_flow = s.max_flow.value_or(kDefaultRunoutRatio * s.rated_flow);
        if (!std::isfinite(max_flow) || !(max_flow > s.rated_flow)) {
          fail_link(s, "max_flow",
                    format_number(max_flow) + " m³/s; expected a run-out flow above the rated "
                    "flow " + format_number(s.rated_flow) + " m³/s");
        }
        const double npsh = s.npsh_required.value_or(default_npsh_required(s.rated_flow));
        if (!std::isfinite(npsh) || npsh < 0.0) {
          fail_link(s, "npsh_required",
                    format_number(npsh) + " m; expected a nonnegative NPSH (0: not checked)");
        }
        for (double p : s.position) {
          if (!std::isfinite(p)) fail_link(s, "position", "is not finite");
        }
        if (!std::isfinite(s.head_linear)) fail_link(s, "head_linear", "is not finite");
        if (!std::isfinite(s.head_quadratic) || !(s.head_quadratic < 0.0)) {
          fail_link(s, "head_quadratic",
                    format_number(s.head_quadratic) +
                        " s²/m⁵; expected a negative a₂ (a head that falls with flow)");
        }
        link.shutoff_head = s.shutoff_head;
        link.head_linear = s.head_linear;
        link.head_quadratic = s.head_quadratic;
        link.q_epsilon = o.pump_regularisation_fraction * s.rated_flow;
        link.rated_flow = s.rated_flow;
        link.max_flow = max_flow;
        link.npsh_required = npsh;
        link.kind_index = net.pump_count();
        net.pump_links.push_back(index);
        net.pump_rated_flow.push_back(s.rated_flow);
        net.pump_max_flow.push_back(max_flow);
        net.pump_npsh_required.push_back(npsh);
        net.pump_position.push_back(s.position);
        break;
      }
      case LinkKind::kOrifice: {
        require_link_positive(s, "area", s.area, "m²");
        require_link_positive(s, "discharge_coefficient", s.discharge_coefficient, "");
        link.area = s.area;
        link.minor_resistance =
            1.0 / (two_g * s.discharge_coefficient * s.discharge_coefficient * s.area * s.area);
        link.q_epsilon = o.regularisation_velocity * s.area;
        link.leak_factor = o.closed_link_conductance * link.minor_resistance * link.q_epsilon;
        link.kind_index = net.orifice_count();
        net.orifice_links.push_back(index);
        net.orifice_nominal_area.push_back(s.area);
        break;
      }
    }
    // Entrance and exit losses where a pipe or valve meets a boundary node (file comment).
    if (s.kind != LinkKind::kPump && s.kind != LinkKind::kOrifice) {
      const double per_k = 1.0 / (two_g * link.area * link.area);
      for (const int end : {link.from, link.to}) {
        if (net.node_kinds[end] == NodeKind::kJunction) continue;
        const int b = net.node_unknown[end];
        const double k_in = net.boundary_entrance_loss[b], k_out = net.boundary_exit_loss[b];
        // Positive Q leaves the from node (entrance) and enters the to node (exit).
        const double sign = end == link.to ? 1.0 : -1.0;
        link.boundary_loss += 0.5 * (k_out + k_in) * per_k;
        link.boundary_loss_skew += sign * 0.5 * (k_out - k_in) * per_k;
      }
    }
    net.links.push_back(link);
    net.link_names.push_back(s.name);
  }
  for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
    if (degree[i] == 0) {
      throw InputError("node '" + spec.nodes[i].name +
                       "': no link connects this node; expected a connected node");
    }
  }
  // Every junction needs a path to a node of known head (tank, sea chest, outlet): otherwise
  // its head is undetermined and the Jacobian singular. Breadth-first from the boundary nodes.
  {
    std::vector<std::vector<int>> adjacent(spec.nodes.size());
    for (const auto& link : net.links) {
      adjacent[static_cast<std::size_t>(link.from)].push_back(link.to);
      adjacent[static_cast<std::size_t>(link.to)].push_back(link.from);
    }
    std::vector<char> reached(spec.nodes.size(), 0);
    std::vector<int> queue;
    for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
      if (spec.nodes[i].kind != NodeKind::kJunction) {
        reached[i] = 1;
        queue.push_back(static_cast<int>(i));
      }
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (int j : adjacent[static_cast<std::size_t>(queue[head])]) {
        if (!reached[static_cast<std::size_t>(j)]) {
          reached[static_cast<std::size_t>(j)] = 1;
          queue.push_back(j);
        }
      }
    }
    std::string cut_off;
    for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
      if (!reached[i]) cut_off += (cut_off.empty() ? "'" : ", '") + spec.nodes[i].name + "'";
    }
    if (!cut_off.empty()) {
      throw InputError("junction " + cut_off +
                       ": no path to a tank, sea chest or outlet; expected every junction "
                       "connected to a node of known head");
    }
  }

  // Jacobian pattern: entries (column, row, kind, link), sorted column-major.
  const int nl = net.link_count();
  const int n = net.state_size();
  enum Tag { kFlow, kFrom, kTo, kFromContinuity, kToContinuity };
  std::vector<std::tuple<int, int, int, int>> entries;
  for (int l = 0; l < nl; ++l) {
    const LinkModel& link = net.links[l];
    entries.emplace_back(l, l, kFlow, l);
    if (net.node_kinds[link.from] == NodeKind::kJunction) {
      const int j = nl + net.node_unknown[link.from];
      entries.emplace_back(j, l, kFrom, l);
      entries.emplace_back(l, j, kFromContinuity, l);
    }
    if (net.node_kinds[link.to] == NodeKind::kJunction) {
      const int j = nl + net.node_unknown[link.to];
      entries.emplace_back(j, l, kTo, l);
      entries.emplace_back(l, j, kToContinuity, l);
    }
  }
  std::sort(entries.begin(), entries.end());
  net.column_starts.assign(n + 1, 0);
  net.slot_link_flow.assign(nl, -1);
  net.slot_link_from.assign(nl, -1);
  net.slot_link_to.assign(nl, -1);
  net.slot_from_continuity.assign(nl, -1);
  net.slot_to_continuity.assign(nl, -1);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto [column, row, tag, l] = entries[k];
    ++net.column_starts[column + 1];
    net.row_indices.push_back(row);
    const int slot = static_cast<int>(k);
    switch (tag) {
      case kFlow: net.slot_link_flow[l] = slot; break;
      case kFrom: net.slot_link_from[l] = slot; break;
      case kTo: net.slot_link_to[l] = slot; break;
      case kFromContinuity: net.slot_from_continuity[l] = slot; break;
      default: net.slot_to_continuity[l] = slot; break;
    }
  }
  for (int c = 0; c < n; ++c) net.column_starts[c + 1] += net.column_starts[c];

  std::vector<std::tuple<int, int, int, int>> boundary_entries;
  for (int l = 0; l < nl; ++l) {
    const LinkModel& link = net.links[l];
    if (net.node_kinds[link.from] != NodeKind::kJunction) {
      boundary_entries.emplace_back(net.node_unknown[link.from], l, kFrom, l);
    }
    if (net.node_kinds[link.to] != NodeKind::kJunction) {
      boundary_entries.emplace_back(net.node_unknown[link.to], l, kTo, l);
    }
  }
  std::sort(boundary_entries.begin(), boundary_entries.end());
  net.boundary_column_starts.assign(net.boundary_count() + 1, 0);
  net.boundary_slot_from.assign(nl, -1);
  net.boundary_slot_to.assign(nl, -1);
  for (std::size_t k = 0; k < boundary_entries.size(); ++k) {
    const auto [column, row, tag, l] = boundary_entries[k];
    ++net.boundary_column_starts[column + 1];
    net.boundary_row_indices.push_back(row);
    (tag == kFrom ? net.boundary_slot_from : net.boundary_slot_to)[l] = static_cast<int>(k);
  }
  for (int c = 0; c < net.boundary_count(); ++c) {
    net.boundary_column_starts[c + 1] += net.boundary_column_starts[c];
  }
  return net;
}

double default_npsh_required(double rated_flow) {
  return std::pow(kDefaultPumpRpm * std::sqrt(std::max(rated_flow, 0.0)) /
                      kDefaultSuctionSpecificSpeed,
                  4.0 / 3.0);
}

}  // namespace floatdock::hydraulics
