// The legend column of the failure picture: a list of items (headers, crack lines, colour
// swatches, a colour scale, an arrow, notes), measured first so that the layout can make room
// for it, then drawn top down.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "host/pictures/picture.hpp"

namespace gbdvib {

struct LegendItem {
  enum Kind { header, line, swatch, swatch_pair, scale, arrow, note } kind = note;
  std::string text;
  std::array<double, 3> colour{}, colour2{};  // line / swatch; swatch_pair's right half
  double line_px = 2;                         // line: its width
  double arrow_px = 0;                        // arrow: its length
  double low = 0, high = 1;                   // scale: the values at its ends, as shown
};

class Legend {
 public:
  void add(const LegendItem& item) { items_.push_back(item); }
  const std::vector<LegendItem>& items() const { return items_; }
  // The widest item (px) and the height of all of them (px) at this font size.
  double width(double font) const;
  double height(double font) const;
  // Draws the items from (x, y), the top left corner, down; returns the y below the last.
  double draw(Canvas& cv, double x, double y, double font) const;

 private:
  std::vector<LegendItem> items_;
};

}  // namespace gbdvib
