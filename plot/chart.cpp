#include "chart.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

namespace droplab {
namespace {

struct Rgb {
  double r, g, b;
};
// Okabe-Ito, for readers with any colour vision.
constexpr Rgb kColours[] = {{0.000, 0.447, 0.698}, {0.835, 0.369, 0.000}, {0.000, 0.620, 0.451},
                            {0.800, 0.475, 0.655}, {0.902, 0.624, 0.000}, {0.337, 0.706, 0.914}};

std::string TickText(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 * step ? 0.0 : v);
  return buf;
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * p;
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(t);
  return ticks;
}

void WriteChartPng(const Chart& c, const std::string& path) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Curve& k : c.curves)
    for (size_t i = 0; i < std::min(k.x.size(), k.y.size()); ++i)
      if (std::isfinite(k.x[i]) && std::isfinite(k.y[i])) {
        x0 = std::min(x0, k.x[i]), x1 = std::max(x1, k.x[i]);
        y0 = std::min(y0, k.y[i]), y1 = std::max(y1, k.y[i]);
      }
  if (!(x1 >= x0)) throw std::runtime_error(path + ": no curve has a finite point to plot");
  if (x1 == x0) x1 = x0 + 1;
  // Dots at the ends would be cut in half by the frame.
  for (const Curve& k : c.curves)
    if (k.markers) {
      const double margin = 0.03 * (x1 - x0);
      x0 -= margin, x1 += margin;
      break;
    }
  if (y1 == y0) y1 = y0 + 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  const std::vector<double> xt = NiceTicks(x0, x1), yt = NiceTicks(y0, y1);

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, c.width, c.height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr_owner(cairo_create(surface.get()),
                                                              cairo_destroy);
  cairo_t* cr = cr_owner.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  const double left = 80, right = c.width - 20, top = 40, bottom = c.height - 60;
  const auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * (right - left); };
  const auto py = [&](double y) { return bottom - (y - y0) / (y1 - y0) * (bottom - top); };
  const auto text = [&](const std::string& s, double x, double y, double ax, double ay) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, x - ax * e.width - e.x_bearing, y + ay * e.height);
    cairo_show_text(cr, s.c_str());
  };

  // Grid and ticks.
  cairo_set_line_width(cr, 1);
  cairo_set_font_size(cr, 13);
  for (double t : xt) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, px(t), top), cairo_line_to(cr, px(t), bottom), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(TickText(t, xt.size() > 1 ? xt[1] - xt[0] : 1), px(t), bottom + 8, 0.5, 1);
  }
  for (double t : yt) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, left, py(t)), cairo_line_to(cr, right, py(t)), cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(TickText(t, yt.size() > 1 ? yt[1] - yt[0] : 1), left - 8, py(t), 1, 0.5);
  }
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 15);
  text(c.x_label, 0.5 * (left + right), c.height - 22, 0.5, 1);
  text(c.title, 0.5 * (left + right), 14, 0.5, 1);
  cairo_save(cr);
  cairo_translate(cr, 22, 0.5 * (top + bottom));
  cairo_rotate(cr, -M_PI / 2);
  text(c.y_label, 0, 0, 0.5, 0.5);
  cairo_restore(cr);

  // Curves, clipped to the plot area, then the legend.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  cairo_set_line_width(cr, 2);
  for (size_t k = 0; k < c.curves.size(); ++k) {
    const Curve& curve = c.curves[k];
    const Rgb& col = kColours[curve.colour % std::size(kColours)];
    cairo_set_source_rgb(cr, col.r, col.g, col.b);
    const double dash[] = {8, 5};
    cairo_set_dash(cr, dash, curve.dashed ? 2 : 0, 0);
    bool pen = false;
    for (size_t i = 0; i < std::min(curve.x.size(), curve.y.size()); ++i) {
      if (!std::isfinite(curve.x[i]) || !std::isfinite(curve.y[i])) {
        pen = false;
        continue;
      }
      (pen ? cairo_line_to : cairo_move_to)(cr, px(curve.x[i]), py(curve.y[i]));
      pen = true;
    }
    cairo_stroke(cr);
    if (curve.markers)
      for (size_t i = 0; i < std::min(curve.x.size(), curve.y.size()); ++i)
        if (std::isfinite(curve.x[i]) && std::isfinite(curve.y[i])) {
          cairo_arc(cr, px(curve.x[i]), py(curve.y[i]), 4, 0, 2 * M_PI);
          cairo_fill(cr);
        }
  }
  cairo_restore(cr);
  cairo_set_font_size(cr, 13);
  // Bottom right, where curves that rise and settle leave room; wide enough for the longest
  // label. Curves without a label are left out.
  double widest = 0;
  int rows = 0;
  for (const Curve& k : c.curves) {
    if (k.label.empty()) continue;
    cairo_text_extents_t e;
    cairo_text_extents(cr, k.label.c_str(), &e);
    widest = std::max(widest, e.x_advance);
    ++rows;
  }
  const double x = right - std::max(240.0, widest + 50);
  if (rows > 0) {  // on a pale box, so that curves passing under it do not cross the text
    const double y_top = bottom - 14 - 18 * (rows - 1) - 11;
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_rectangle(cr, x - 8, y_top, right - x, bottom - 3 - y_top);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
  }
  for (size_t k = 0, row = 0; k < c.curves.size(); ++k) {
    if (c.curves[k].label.empty()) continue;
    const Rgb& col = kColours[c.curves[k].colour % std::size(kColours)];
    const double y = bottom - 14 - 18 * (rows - 1 - static_cast<int>(row++));
    cairo_set_source_rgb(cr, col.r, col.g, col.b);
    cairo_set_line_width(cr, 2);
    const double dash[] = {8, 5};
    cairo_set_dash(cr, dash, c.curves[k].dashed ? 2 : 0, 0);
    cairo_move_to(cr, x, y), cairo_line_to(cr, x + 30, y), cairo_stroke(cr);
    if (c.curves[k].markers) cairo_arc(cr, x + 15, y, 4, 0, 2 * M_PI), cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(c.curves[k].label, x + 38, y, 0, 0.5);
  }

  cairo_surface_flush(surface.get());
  if (cairo_surface_write_to_png(surface.get(), path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write the PNG");
}

}  // namespace droplab
