// badatp loader: BADA.GPF reader (BADA 3.7 section 6.8) and its mapping onto badatp::Globals (section 5).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/model.hpp"

namespace badatp {

/// Flight class of a GPF parameter (6.8.2).
enum class FlightClass { Civil, Military };
/// Flight phase of a GPF parameter (6.8.2): to, ic, cl, cr, des, hold, app, lnd, gnd.
enum class GpfPhase { TO, IC, CL, CR, DES, HOLD, APP, LND, GND };

/// One parameter line of BADA.GPF: 'CD', 1X, A15, 1X, A7, 1X, A16, 1X, A29, 1X, E10.5 (6.8.3).
/// Every line is kept, including parameter names unknown to this library.
struct GpfEntry {
  std::string name;                  ///< e.g. "ang_bank_nom" (case as in the file)
  std::vector<FlightClass> flight;   ///< in file order
  std::vector<EngineType> engines;   ///< in file order
  std::vector<GpfPhase> phases;      ///< in file order
  double value = 0;
  std::string flight_text, engine_text, phase_text, value_text;  ///< fields as printed (trimmed)
  std::string comment;  ///< the preceding comment line (description and unit), trimmed, without "CC" and '/'
  int line = 0;         ///< 1-based line number in the file

  bool has(FlightClass f) const;
  bool has(EngineType e) const;
  bool has(GpfPhase p) const;
};

/// Contents of a BADA.GPF file.
struct Gpf {
  std::string creation_date, modification_date;
  std::vector<GpfEntry> entries;  ///< every parameter line, in file order

  /// Entries whose name equals `name` (case-insensitive).
  std::vector<const GpfEntry*> find(const std::string& name) const;
  /// Entries whose name is not one of the section 5 parameters mapped by to_globals().
  std::vector<const GpfEntry*> unknown() const;
};

/// True for the parameter names of section 5 / 6.8 that to_globals() maps (case-insensitive).
bool is_known_gpf_parameter(const std::string& name);

/// Parse BADA.GPF text. Engine classes accept "jet,turbo,piston" and upper-case or abbreviated forms
/// (JET, TURBO, TURBOPROP, TP, PISTON, PIST, "ALL"); phases accept "ld"/"land" for lnd, "ap" for app.
Gpf parse_gpf(const std::string& text, const std::string& file);
Gpf load_gpf(const std::filesystem::path& path);

/// Map the GPF onto Globals. Parameters absent from the file keep the manual's defaults; each such
/// absence (and each unknown parameter) is appended to `notes` when given.
Globals to_globals(const Gpf& gpf, std::vector<std::string>* notes = nullptr);
/// The GPF that to_globals() maps back onto `g`: the 44 parameter lines of the manual, in its order.
Gpf gpf_from_globals(const Globals& g, const std::string& creation_date = "", const std::string& modification_date = "");

/// Lower-case name of a phase as in the file ("to", ..., "gnd").
const char* to_string(GpfPhase p) noexcept;

}  // namespace badatp
