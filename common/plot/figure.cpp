#include "common/plot/figure.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace taut::plot {

namespace {
constexpr double kLeft = 70, kRight = 20, kTop = 40, kBottom = 55;

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void apply(cairo_t* cr, const Style& s) {
  cairo_set_line_width(cr, s.width);
  cairo_set_dash(cr, s.dash.empty() ? nullptr : s.dash.data(), static_cast<int>(s.dash.size()), 0);
}

std::string tick_text(double v, double step) {
  char b[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(b, sizeof b, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return b;
}
}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo) || target < 1) return out;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push_back(v);
  return out;
}

Figure::Figure(int width_px, int height_px, std::string title)
    : width_(width_px), height_(height_px), title_(std::move(title)) {}

void Figure::set_labels(std::string x_label, std::string y_label) {
  x_label_ = std::move(x_label);
  y_label_ = std::move(y_label);
}

void Figure::set_limits(double x0, double x1, double y0, double y1, bool equal_aspect) {
  x0_ = x0;
  x1_ = x1 > x0 ? x1 : x0 + 1;
  y0_ = y0;
  y1_ = y1 > y0 ? y1 : y0 + 1;
  equal_ = equal_aspect;
  if (equal_) {
    const double pw = width_ - kLeft - kRight, ph = height_ - kTop - kBottom;
    const double sx = (x1_ - x0_) / pw, sy = (y1_ - y0_) / ph;
    const double s = std::max(sx, sy);
    const double cx = (x0_ + x1_) / 2, cy = (y0_ + y1_) / 2;
    x0_ = cx - s * pw / 2;
    x1_ = cx + s * pw / 2;
    y0_ = cy - s * ph / 2;
    y1_ = cy + s * ph / 2;
  }
}

void Figure::polygon(const Points& ring, const Style& s) {
  items_.push_back({Item::kPolygon, ring, s, 0, ""});
}
void Figure::polyline(const Points& pts, const Style& s) {
  items_.push_back({Item::kPolyline, pts, s, 0, ""});
}
void Figure::marker(double x, double y, const Style& s, double size_px, std::string label) {
  items_.push_back({Item::kMarker, {{x, y}}, s, size_px, std::move(label)});
}
void Figure::arrow(double x0, double y0, double x1, double y1, const Style& s, std::string label) {
  items_.push_back({Item::kArrow, {{x0, y0}, {x1, y1}}, s, 10, std::move(label)});
}
void Figure::legend(std::string label, const Style& s) {
  legend_.emplace_back(std::move(label), s);
}

double Figure::px(double x) const {
  const double pw = width_ - kLeft - kRight;
  return kLeft + (x - x0_) / (x1_ - x0_) * pw;
}

double Figure::py(double y) const {
  const double ph = height_ - kTop - kBottom;
  return kTop + ph - (y - y0_) / (y1_ - y0_) * ph;
}

// Grid lines and tick labels.
void Figure::draw_grid(void* cairo) const {
  auto* cr = static_cast<cairo_t*>(cairo);
  const double pw = width_ - kLeft - kRight, ph = height_ - kTop - kBottom;
  auto X = [&](double x) { return px(x); };
  auto Y = [&](double y) { return py(y); };
  cairo_set_font_size(cr, 11);
  cairo_set_line_width(cr, 0.5);
  const auto xt = nice_ticks(x0_, x1_, std::max(3, static_cast<int>(pw / 90)));
  const auto yt = nice_ticks(y0_, y1_, std::max(3, static_cast<int>(ph / 70)));
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  cairo_text_extents_t ext;
  for (double v : xt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, X(v), kTop);
    cairo_line_to(cr, X(v), kTop + ph);
    cairo_stroke(cr);
    const std::string t = tick_text(v, xstep);
    cairo_text_extents(cr, t.c_str(), &ext);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_move_to(cr, X(v) - ext.width / 2, kTop + ph + 16);
    cairo_show_text(cr, t.c_str());
  }
  for (double v : yt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, kLeft, Y(v));
    cairo_line_to(cr, kLeft + pw, Y(v));
    cairo_stroke(cr);
    const std::string t = tick_text(v, ystep);
    cairo_text_extents(cr, t.c_str(), &ext);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_move_to(cr, kLeft - 6 - ext.width, Y(v) + ext.height / 2);
    cairo_show_text(cr, t.c_str());
  }
}

void Figure::draw_item(void* cairo, const Item& it) const {
  auto* cr = static_cast<cairo_t*>(cairo);
  auto X = [&](double x) { return px(x); };
  auto Y = [&](double y) { return py(y); };
  apply(cr, it.style);
  switch (it.kind) {
    case Item::kPolygon:
    case Item::kPolyline: {
      if (it.pts.empty()) break;
      cairo_new_path(cr);
      for (const auto& p : it.pts) cairo_line_to(cr, X(p[0]), Y(p[1]));
      if (it.kind == Item::kPolygon) {
        cairo_close_path(cr);
        if (it.style.fill.a > 0) {
          set_color(cr, it.style.fill);
          cairo_fill_preserve(cr);
        }
      }
      set_color(cr, it.style.stroke);
      cairo_stroke(cr);
      break;
    }
    case Item::kMarker: {
      const double x = X(it.pts[0][0]), y = Y(it.pts[0][1]);
      cairo_new_path(cr);
      cairo_arc(cr, x, y, it.size / 2, 0, 2 * M_PI);
      set_color(cr, it.style.fill.a > 0 ? it.style.fill : it.style.stroke);
      cairo_fill_preserve(cr);
      set_color(cr, it.style.stroke);
      cairo_stroke(cr);
      if (!it.label.empty()) {
        cairo_set_font_size(cr, 12);
        cairo_move_to(cr, x + it.size, y - it.size);
        cairo_show_text(cr, it.label.c_str());
      }
      break;
    }
    case Item::kArrow: {
      const double ax = X(it.pts[0][0]), ay = Y(it.pts[0][1]);
      const double bx = X(it.pts[1][0]), by = Y(it.pts[1][1]);
      const double ang = std::atan2(by - ay, bx - ax);
      set_color(cr, it.style.stroke);
      cairo_new_path(cr);
      cairo_move_to(cr, ax, ay);
      cairo_line_to(cr, bx, by);
      cairo_stroke(cr);
      cairo_move_to(cr, bx, by);
      cairo_line_to(cr, bx - it.size * std::cos(ang - 0.4), by - it.size * std::sin(ang - 0.4));
      cairo_line_to(cr, bx - it.size * std::cos(ang + 0.4), by - it.size * std::sin(ang + 0.4));
      cairo_close_path(cr);
      cairo_fill(cr);
      if (!it.label.empty()) {
        cairo_set_font_size(cr, 12);
        cairo_move_to(cr, std::min(ax, bx), std::min(ay, by) - 6);
        cairo_show_text(cr, it.label.c_str());
      }
      break;
    }
  }
}

// The legend, top right inside the plot.
void Figure::draw_legend(void* cairo) const {
  auto* cr = static_cast<cairo_t*>(cairo);
  const double pw = width_ - kLeft - kRight;
  cairo_text_extents_t ext;
  cairo_set_font_size(cr, 11);
  double w = 0;
  for (const auto& [label, s] : legend_) {
    cairo_text_extents(cr, label.c_str(), &ext);
    w = std::max(w, ext.width);
  }
  const double lx = kLeft + pw - w - 48, ly = kTop + 8, row = 16;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, lx - 6, ly - 4, w + 50, row * static_cast<double>(legend_.size()) + 6);
  cairo_fill(cr);
  double y = ly + row / 2;
  for (const auto& [label, s] : legend_) {
    if (s.fill.a > 0) {
      set_color(cr, s.fill);
      cairo_rectangle(cr, lx, y - 5, 26, 10);
      cairo_fill(cr);
    }
    apply(cr, s);
    set_color(cr, s.stroke);
    cairo_move_to(cr, lx, y);
    cairo_line_to(cr, lx + 26, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, lx + 34, y + 4);
    cairo_show_text(cr, label.c_str());
    y += row;
  }
}

void Figure::render(void* cairo) const {
  auto* cr = static_cast<cairo_t*>(cairo);
  const double pw = width_ - kLeft - kRight, ph = height_ - kTop - kBottom;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  draw_grid(cr);
  // Data, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, kLeft, kTop, pw, ph);
  cairo_clip(cr);
  for (const auto& it : items_) draw_item(cr, it);
  cairo_restore(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, kLeft, kTop, pw, ph);
  cairo_stroke(cr);

  // Title and axis labels.
  cairo_text_extents_t ext;
  cairo_set_font_size(cr, 15);
  cairo_text_extents(cr, title_.c_str(), &ext);
  cairo_move_to(cr, kLeft + (pw - ext.width) / 2, kTop - 14);
  cairo_show_text(cr, title_.c_str());
  cairo_set_font_size(cr, 12);
  cairo_text_extents(cr, x_label_.c_str(), &ext);
  cairo_move_to(cr, kLeft + (pw - ext.width) / 2, height_ - 14);
  cairo_show_text(cr, x_label_.c_str());
  cairo_save(cr);
  cairo_text_extents(cr, y_label_.c_str(), &ext);
  cairo_move_to(cr, 18, kTop + (ph + ext.width) / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, y_label_.c_str());
  cairo_restore(cr);

  if (!legend_.empty()) draw_legend(cr);
}

void Figure::save_png(const std::string& path) const {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_);
  cairo_t* cr = cairo_create(s);
  render(cr);
  cairo_destroy(cr);
  const auto st = cairo_surface_write_to_png(s, path.c_str());
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(path + ": cannot write PNG: " + cairo_status_to_string(st));
  }
}

void Figure::save_svg(const std::string& path) const {
  cairo_surface_t* s = cairo_svg_surface_create(path.c_str(), width_, height_);
  cairo_t* cr = cairo_create(s);
  render(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  const auto st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(path + ": cannot write SVG: " + cairo_status_to_string(st));
  }
}

}  // namespace taut::plot
