// A tiny SVG line-chart writer for the trajectory tool (altitude and speeds against distance, and the
// ground track of a flight plan beside them).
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

/// A ground track: the flown path and labelled points (waypoints, fields), longitude and latitude in degrees.
struct GroundTrack {
  struct Mark {
    std::string name;
    double lon_deg, lat_deg;
    bool field = false;  ///< an aerodrome (drawn as a square), else a waypoint (a circle)
  };
  std::vector<double> lon_deg, lat_deg;
  std::vector<Mark> marks;
};

/// An SVG document with the panels stacked vertically, sharing the x axis.
std::string svg_chart(const std::string& title, const std::string& x_label, const std::vector<Panel>& panels);

/// The same with a ground-track panel (a <g class="map">, equirectangular at the mean latitude, so that
/// shapes are kept) to the right of the stacked panels.
std::string svg_chart(const std::string& title, const std::string& x_label, const std::vector<Panel>& panels,
                      const GroundTrack& track);

/// Escape text for XML.
std::string xml_escape(const std::string& s);

}  // namespace badatp::tools
