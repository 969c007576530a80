#include "svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace badatp::tools {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {
/// A "nice" tick step for a range (1, 2, 5 × 10^k).
double nice_step(double range, int target) {
  if (!(range > 0)) return 1.0;
  const double raw = range / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}
std::string num(double v) {
  std::string s = fmt::format("{:.6g}", v);
  return s;
}
}  // namespace

namespace {

/// The ground-track panel in the box (x0, y0, w, h): equirectangular at the mean latitude (x ∝ lon·cos φm,
/// y ∝ lat, one scale for both so that the shapes are kept), a graticule, the path and the marks.
std::string map_panel(const GroundTrack& t, double x0, double y0, double w, double h) {
  double lon0 = HUGE_VAL, lon1 = -HUGE_VAL, lat0 = HUGE_VAL, lat1 = -HUGE_VAL;
  const auto extend = [&](double lon, double lat) {
    if (!std::isfinite(lon) || !std::isfinite(lat)) return;
    lon0 = std::min(lon0, lon);
    lon1 = std::max(lon1, lon);
    lat0 = std::min(lat0, lat);
    lat1 = std::max(lat1, lat);
  };
  for (std::size_t i = 0; i < t.lon_deg.size() && i < t.lat_deg.size(); ++i) extend(t.lon_deg[i], t.lat_deg[i]);
  for (const auto& m : t.marks) extend(m.lon_deg, m.lat_deg);
  if (!(lon1 >= lon0)) {
    lon0 = lat0 = 0;
    lon1 = lat1 = 1;
  }
  const double lat_c = 0.5 * (lat0 + lat1), lon_c = 0.5 * (lon0 + lon1);
  const double k = std::max(std::cos(lat_c * 3.14159265358979323846 / 180.0), 0.05);
  const double span_x = std::max((lon1 - lon0) * k, 0.05) * 1.16, span_y = std::max(lat1 - lat0, 0.05) * 1.16;
  const double scale = std::min(w / span_x, h / span_y);  // px per degree of latitude
  const auto X = [&](double lon) { return x0 + w / 2 + (lon - lon_c) * k * scale; };
  const auto Y = [&](double lat) { return y0 + h / 2 - (lat - lat_c) * scale; };
  const double vis_lon0 = lon_c - w / 2 / (k * scale), vis_lon1 = lon_c + w / 2 / (k * scale);
  const double vis_lat0 = lat_c - h / 2 / scale, vis_lat1 = lat_c + h / 2 / scale;
  std::string o = "<g class=\"map\" id=\"ground-track\">\n";
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", num(x0),
                   num(y0), num(w), num(h));
  const double step = nice_step(std::max(vis_lon1 - vis_lon0, vis_lat1 - vis_lat0), 6);
  for (double lon = std::ceil(vis_lon0 / step) * step; lon <= vis_lon1; lon += step)
    o += fmt::format("<line x1=\"{0}\" x2=\"{0}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{0}\" y=\"{3}\" text-anchor=\"middle\">{4}°</text>\n",
                     num(X(lon)), num(y0), num(y0 + h), num(y0 + h + 16), num(std::round(lon / step) * step + 0.0));
  for (double lat = std::ceil(vis_lat0 / step) * step; lat <= vis_lat1; lat += step)
    o += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{3}\" y=\"{4}\">{5}°</text>\n",
                     num(x0), num(x0 + w), num(Y(lat)), num(x0 + w + 6), num(Y(lat) + 4), num(std::round(lat / step) * step + 0.0));
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">longitude [deg] (ground track)</text>\n",
                   num(x0 + w / 2), num(y0 + h + 34));
  o += fmt::format("<text transform=\"translate({},{}) rotate(90)\" text-anchor=\"middle\">latitude [deg]</text>\n",
                   num(x0 + w + 48), num(y0 + h / 2));
  std::string pts;
  for (std::size_t i = 0; i < t.lon_deg.size() && i < t.lat_deg.size(); ++i)
    if (std::isfinite(t.lon_deg[i]) && std::isfinite(t.lat_deg[i]))
      pts += fmt::format("{:.2f},{:.2f} ", X(t.lon_deg[i]), Y(t.lat_deg[i]));
  o += fmt::format("<polyline class=\"track\" data-name=\"ground track\" fill=\"none\" stroke=\"#1f77b4\" "
                   "stroke-width=\"1.6\" points=\"{}\"/>\n",
                   pts);
  for (const auto& m : t.marks) {
    if (!std::isfinite(m.lon_deg) || !std::isfinite(m.lat_deg)) continue;
    const double x = X(m.lon_deg), y = Y(m.lat_deg);
    o += m.field ? fmt::format("<rect class=\"field\" x=\"{}\" y=\"{}\" width=\"8\" height=\"8\" fill=\"#d62728\"/>", num(x - 4),
                               num(y - 4))
                 : fmt::format("<circle class=\"waypoint\" cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"#222\"/>", num(x), num(y));
    const bool at_right = x > x0 + w - 60;  // the label to the left of its point, inside the box
    o += fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\" font-size=\"11\"{}{}>{}</text>\n",
                     num(at_right ? x - 5 : x + 5), num(y - 5), at_right ? " text-anchor=\"end\"" : "",
                     m.field ? " font-weight=\"bold\"" : "", xml_escape(m.name));
  }
  return o + "</g>\n";
}

/// The chart's layout [px]: the stacked panels' width (with the margins for the y labels on the left
/// and the legend on the right), the title's band on top, a panel's height and the gap below it.
struct Layout {
  double chart_w = 900, left = 80, right = 150, top = 40, panel_h = 260, gap = 50;
  double plot_w() const { return chart_w - left - right; }
};

/// The range of the x values of every series ([0, 1] when there is none or one value).
std::pair<double, double> x_range(const std::vector<Panel>& panels) {
  double xmin = HUGE_VAL, xmax = -HUGE_VAL;
  for (const auto& p : panels)
    for (const auto& s : p.series)
      for (double x : s.x) {
        xmin = std::min(xmin, x);
        xmax = std::max(xmax, x);
      }
  if (!(xmax > xmin)) {
    xmin = 0;
    xmax = 1;
  }
  return {xmin, xmax};
}

/// The y axis of a panel: its range widened to whole tick steps, and the step.
struct YAxis {
  double ymin, ymax, step;
};

YAxis y_axis(const Panel& p) {
  double ymin = HUGE_VAL, ymax = -HUGE_VAL;
  for (const auto& s : p.series)
    for (double y : s.y) {
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
  if (!(ymax > ymin)) {
    ymin = std::isfinite(ymin) ? ymin - 1 : 0;
    ymax = ymin + 2;
  }
  const double ys = nice_step(ymax - ymin, 6);
  return {std::floor(ymin / ys) * ys, std::ceil(ymax / ys) * ys, ys};
}

/// Panel `k` of the chart (x from xmin to xmax): its box, the grid and its labels, the axes' labels,
/// and its series with their legend.
std::string panel_svg(const Panel& p, std::size_t k, const std::string& x_label, double xmin, double xmax,
                      const Layout& L) {
  const double left = L.left, pw = L.plot_w(), panel_h = L.panel_h;
  const double y0 = L.top + static_cast<double>(k) * (panel_h + L.gap);
  const auto [ymin, ymax, ys] = y_axis(p);
  auto X = [&](double x) { return left + (x - xmin) / (xmax - xmin) * pw; };
  auto Y = [&, ymin = ymin, ymax = ymax](double y) { return y0 + panel_h - (y - ymin) / (ymax - ymin) * panel_h; };
  std::string o = fmt::format("<g class=\"panel\" id=\"panel{}\">\n", k);
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", num(left),
                   num(y0), num(pw), num(panel_h));
  for (double y = ymin; y <= ymax + 1e-9 * ys; y += ys) {
    o += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{3}\" y=\"{4}\" text-anchor=\"end\">{5}</text>\n",
                     num(left), num(left + pw), num(Y(y)), num(left - 6), num(Y(y) + 4), num(y));
  }
  const double xs = nice_step(xmax - xmin, 10);
  for (double x = std::ceil(xmin / xs) * xs; x <= xmax + 1e-9 * xs; x += xs) {
    o += fmt::format("<line x1=\"{0}\" x2=\"{0}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{0}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                     num(X(x)), num(y0), num(y0 + panel_h), num(y0 + panel_h + 16), num(x));
  }
  o += fmt::format("<text transform=\"translate({},{}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                   num(left - 55), num(y0 + panel_h / 2), xml_escape(p.y_label));
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", num(left + pw / 2),
                   num(y0 + panel_h + 34), xml_escape(x_label));
  for (std::size_t j = 0; j < p.series.size(); ++j) {
    const auto& s = p.series[j];
    std::string pts;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      pts += fmt::format("{:.2f},{:.2f} ", X(s.x[i]), Y(s.y[i]));
    o += fmt::format("<polyline class=\"series\" data-name=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\" "
                     "points=\"{}\"/>\n",
                     xml_escape(s.name), xml_escape(s.color), pts);
    o += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"2\"/>"
                     "<text x=\"{4}\" y=\"{5}\">{6}</text>\n",
                     num(left + pw + 10), num(left + pw + 30), num(y0 + 14 + 18 * static_cast<double>(j)), xml_escape(s.color),
                     num(left + pw + 35), num(y0 + 18 + 18 * static_cast<double>(j)), xml_escape(s.name));
  }
  return o + "</g>\n";
}

std::string chart(const std::string& title, const std::string& x_label, const std::vector<Panel>& panels,
                  const GroundTrack* track) {
  const Layout L;
  const double map_x = L.chart_w + 20, map_w = 440;
  const double W = track ? map_x + map_w + 70 : L.chart_w;
  const double H = L.top + static_cast<double>(panels.size()) * (L.panel_h + L.gap) + 10;
  const auto [xmin, xmax] = x_range(panels);
  std::string o = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<title>{2}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{3}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">{2}</text>\n",
      num(W), num(H), xml_escape(title), num(L.left));
  for (std::size_t k = 0; k < panels.size(); ++k) o += panel_svg(panels[k], k, x_label, xmin, xmax, L);
  if (track)
    o += map_panel(*track, map_x, L.top, map_w,
                   static_cast<double>(std::max<std::size_t>(panels.size(), 1)) * (L.panel_h + L.gap) - L.gap);
  o += "</svg>\n";
  return o;
}

}  // namespace

std::string svg_chart(const std::string& title, const std::string& x_label, const std::vector<Panel>& panels) {
  return chart(title, x_label, panels, nullptr);
}

std::string svg_chart(const std::string& title, const std::string& x_label, const std::vector<Panel>& panels,
                      const GroundTrack& track) {
  return chart(title, x_label, panels, &track);
}

}  // namespace badatp::tools
