#include "svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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

std::string svg_chart(const std::string& title, const std::string& x_label, const std::vector<Panel>& panels) {
  const double W = 900, left = 80, right = 150, top = 40, panel_h = 260, gap = 50;
  const double H = top + static_cast<double>(panels.size()) * (panel_h + gap) + 10;
  const double pw = W - left - right;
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
  std::string o = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<title>{2}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{3}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">{2}</text>\n",
      num(W), num(H), xml_escape(title), num(left));
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const auto& p = panels[k];
    const double y0 = top + static_cast<double>(k) * (panel_h + gap);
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
    ymin = std::floor(ymin / ys) * ys;
    ymax = std::ceil(ymax / ys) * ys;
    auto X = [&](double x) { return left + (x - xmin) / (xmax - xmin) * pw; };
    auto Y = [&](double y) { return y0 + panel_h - (y - ymin) / (ymax - ymin) * panel_h; };
    o += fmt::format("<g class=\"panel\" id=\"panel{}\">\n", k);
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
    o += "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

}  // namespace badatp::tools
