// What the cells of a failure picture are coloured by (`gbdvib pictures --colour-by`): the
// minerals, or one value per cell on a colour scale (damage, displacement, velocity), or the
// fragments; the value per cell and the colour scale.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "kernels/engine.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

enum class ColourBy { mineral, damage, displacement, velocity, fragment };

// "mineral", "damage", … (the option's values).
const char* colour_by_name(ColourBy c);
// The mode of an option's value. Throws std::invalid_argument naming the option, the value and
// the values allowed.
ColourBy parse_colour_by(const std::string& value, const std::string& option = "--colour-by");
// The modes that draw one value per cell on a colour scale.
inline bool is_scalar(ColourBy c) { return c == ColourBy::damage || c == ColourBy::displacement || c == ColourBy::velocity; }

// The scale's title with its unit ("damage (fraction of bonds and angles ruptured)", …) and the
// factor from the value's SI unit to the unit shown (mm for displacements).
std::string scalar_title(ColourBy c);
double scalar_display_factor(ColourBy c);

// Per cell (HostModel::blocks() order): damage, the fraction of its bonds and angles ruptured;
// displacement, the mean |x − X| of its nodes (m); velocity, the mean |v| of its nodes (m/s).
// Throws std::invalid_argument for a mode that is not a scalar one.
std::vector<double> cell_values(const HostModel& m, const StateSnapshot& st, ColourBy c);

// The top of the colour scale: 1 for damage; the largest finite value otherwise (a tiny
// positive number when all are zero, so the scale is never empty).
double scale_top(ColourBy c, const std::vector<double>& values);

// A sequential colour scale (viridis-like, dark blue at 0 to yellow at 1) at t, clamped to [0, 1].
std::array<double, 3> scale_colour(double t);

}  // namespace gbdvib
