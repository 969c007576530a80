// A tiny SVG line-chart writer for the trajectory tool (altitude and speeds against distance).
#pragma once

#include <string>
#include <vector>

namespace badatp::tools {

struct Series {
  std::string name;
  std::string color;
  std::vector<double> x, y;
};

struct Panel {
  std::string y_label;
  std::vector<Series> series;
};

/// An SVG document with the panels stacked vertically, sharing the x axis.
std::string svg_chart(const std::string& title, const std::string& x_label, const std::vector<Panel>& panels);

/// Escape text for XML.
std::string xml_escape(const std::string& s);

}  // namespace badatp::tools
