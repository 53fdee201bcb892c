// Section properties of the girder from plates (formulas in section_properties.hpp).
#include "floatdock/structure/section_properties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "floatdock/core/errors.hpp"

namespace floatdock::structure {

const char* to_string(PlateOrientation orientation) {
  return orientation == PlateOrientation::kHorizontal ? "horizontal" : "vertical";
}

PlateOrientation plate_orientation_from_string(const std::string& field, const std::string& text) {
  if (text == "horizontal") return PlateOrientation::kHorizontal;
  if (text == "vertical") return PlateOrientation::kVertical;
  throw InputError(field + ": '" + text + "'; expected 'horizontal' or 'vertical'");
}

SectionProperties section_properties_from_plates(const std::vector<Plate>& plates,
                                                 double youngs_modulus, double poisson_ratio) {
  require_positive("youngs_modulus (Pa)", youngs_modulus);
  require_finite("poisson_ratio", poisson_ratio);
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5)) {
    throw InputError("poisson_ratio: " + format_number(poisson_ratio) +
                     "; expected -1 < poisson_ratio < 0.5");
  }
  if (plates.empty()) throw InputError("plates: empty; expected at least one plate");
  double area = 0.0;
  double first_moment = 0.0;
  double shear_area = 0.0;
  double z_top = -std::numeric_limits<double>::infinity();
  double z_bottom = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plates.size(); ++i) {
    const Plate& p = plates[i];
    const std::string field = "plates[" + std::to_string(i) + "]";
    require_positive(field + ".thickness (m)", p.thickness);
    require_positive(field + ".width (m)", p.width);
    require_finite(field + ".y (m)", p.y);
    require_finite(field + ".z (m)", p.z);
    const double a = p.thickness * p.width;
    area += a;
    first_moment += a * p.z;
    const bool vertical = p.orientation == PlateOrientation::kVertical;
    if (vertical) shear_area += a;
    const double half = vertical ? 0.5 * p.width : 0.0;
    z_top = std::max(z_top, p.z + half);
    z_bottom = std::min(z_bottom, p.z - half);
  }
  if (!(shear_area > 0.0)) {
    throw InputError("plates: no vertical plate; expected at least one web (shear area > 0)");
  }
  const double neutral_axis = first_moment / area;
  double second_moment = 0.0;
  for (const Plate& p : plates) {
    const double a = p.thickness * p.width;
    const double d = p.z - neutral_axis;
    const double own = p.orientation == PlateOrientation::kVertical
                           ? p.thickness * p.width * p.width * p.width / 12.0
                           : p.width * p.thickness * p.thickness * p.thickness / 12.0;
    second_moment += a * d * d + own;
  }
  const double lever_top = z_top - neutral_axis;
  const double lever_bottom = neutral_axis - z_bottom;
  const double scale = std::max(1.0, z_top - z_bottom);
  if (!(lever_top > 1e-12 * scale) || !(lever_bottom > 1e-12 * scale)) {
    throw InputError("plates: the extreme fibres z ∈ [" + format_number(z_bottom) + ", " +
                     format_number(z_top) + "] m do not enclose the neutral axis z = " +
                     format_number(neutral_axis) + " m; expected plates above and below it");
  }
  SectionProperties s;
  s.youngs_modulus = youngs_modulus;
  s.shear_modulus = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  s.area = area;
  s.neutral_axis_z = neutral_axis;
  s.second_moment = second_moment;
  s.shear_area = shear_area;
  s.section_modulus_deck = second_moment / lever_top;
  s.section_modulus_bottom = second_moment / lever_bottom;
  return s;
}

const SectionProperties& check_section_properties(const std::string& field,
                                                  const SectionProperties& s) {
  require_positive(field + ".youngs_modulus (Pa)", s.youngs_modulus);
  require_positive(field + ".shear_modulus (Pa)", s.shear_modulus);
  require_positive(field + ".area (m²)", s.area);
  require_finite(field + ".neutral_axis_z (m)", s.neutral_axis_z);
  require_positive(field + ".second_moment (m⁴)", s.second_moment);
  require_positive(field + ".shear_area (m²)", s.shear_area);
  require_positive(field + ".section_modulus_deck (m³)", s.section_modulus_deck);
  require_positive(field + ".section_modulus_bottom (m³)", s.section_modulus_bottom);
  return s;
}

}  // namespace floatdock::structure
