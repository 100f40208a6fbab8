#pragma once
// Line figures drawn with Cairo into PNG and SVG: axes with ticks and labels, polygons,
// polylines, markers, arrows, a legend. Enough for Taut's map (Fig. 6) and heading (Fig. 7)
// plots; pure (Cairo only), so any tool can draw. Coordinates are data units; the figure maps
// them into the plot area, optionally with equal aspect (maps).

#include <array>
#include <string>
#include <vector>

namespace taut::plot {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};

struct Style {
  Color stroke{0, 0, 0, 1};
  Color fill{0, 0, 0, 0};    // alpha 0: not filled
  double width = 1.0;        // [px]
  std::vector<double> dash;  // [px] on/off lengths; empty: solid
};

using Points = std::vector<std::array<double, 2>>;

class Figure {
 public:
  Figure(int width_px, int height_px, std::string title);

  void set_labels(std::string x_label, std::string y_label);
  // Data limits; with equal_aspect one data unit has the same length on both axes.
  void set_limits(double x0, double x1, double y0, double y1, bool equal_aspect);

  void polygon(const Points& ring, const Style& s);
  void polyline(const Points& pts, const Style& s);
  void marker(double x, double y, const Style& s, double size_px = 6, std::string label = "");
  void arrow(double x0, double y0, double x1, double y1, const Style& s, std::string label = "");
  void legend(std::string label, const Style& s);

  // Throw std::runtime_error naming the file on failure.
  void save_png(const std::string& path) const;
  void save_svg(const std::string& path) const;

 private:
  struct Item {
    enum Kind { kPolygon, kPolyline, kMarker, kArrow } kind;
    Points pts;
    Style style;
    double size = 0;
    std::string label;
  };
  void render(void* cairo) const;  // cairo_t*
  void draw_grid(void* cairo) const;
  void draw_item(void* cairo, const Item& it) const;
  void draw_legend(void* cairo) const;
  double px(double x) const;  // plot coordinates to the image's
  double py(double y) const;

  int width_, height_;
  std::string title_, x_label_, y_label_;
  double x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
  bool equal_ = false;
  std::vector<Item> items_;
  std::vector<std::pair<std::string, Style>> legend_;
};

// Round tick values covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace taut::plot
