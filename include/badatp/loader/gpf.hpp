/// @file
/// @brief badatp loader: BADA.GPF reader (BADA 3.7 section 6.8) and its mapping onto badatp::Globals (section 5).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "badatp/loader/error.hpp"
#include "badatp/model/aircraft.hpp"

namespace badatp {

/// Flight class of a GPF parameter (6.8.2).
enum class FlightClass { Civil, Military };
/// @var FlightClass::Civil
/// Civil flights ("civ").
/// @var FlightClass::Military
/// Military flights ("mil").

/// Flight phase of a GPF parameter (6.8.2): to, ic, cl, cr, des, hold, app, lnd, gnd.
enum class GpfPhase { TO, IC, CL, CR, DES, HOLD, APP, LND, GND };
/// @var GpfPhase::TO
/// Take-off ("to").
/// @var GpfPhase::IC
/// Initial climb ("ic").
/// @var GpfPhase::CL
/// Climb ("cl").
/// @var GpfPhase::CR
/// Cruise ("cr").
/// @var GpfPhase::DES
/// Descent ("des").
/// @var GpfPhase::HOLD
/// Holding ("hold").
/// @var GpfPhase::APP
/// Approach ("app").
/// @var GpfPhase::LND
/// Landing ("lnd").
/// @var GpfPhase::GND
/// Ground ("gnd").

/// One parameter line of BADA.GPF: 'CD', 1X, A15, 1X, A7, 1X, A16, 1X, A29, 1X, E10.5 (6.8.3).
/// Every line is kept, including parameter names unknown to this library.
struct GpfEntry {
  std::string name;                  ///< e.g. "ang_bank_nom" (case as in the file)
  std::vector<FlightClass> flight;   ///< in file order
  std::vector<EngineType> engines;   ///< in file order
  std::vector<GpfPhase> phases;      ///< in file order
  double value = 0;                  ///< the parameter's value, in the unit of its comment line
  /// @var flight_text
  /// The flight class field as printed (trimmed), such as "civ".
  /// @var engine_text
  /// The engine type field as printed (trimmed), such as "jet,turbo,piston".
  /// @var phase_text
  /// The phase field as printed (trimmed), such as "to,lnd".
  /// @var value_text
  /// The value field as printed (trimmed), such as ".20000E+01".
  std::string flight_text, engine_text, phase_text, value_text;  // fields as printed (trimmed)
  std::string comment;  ///< the preceding comment line (description and unit), trimmed, without "CC" and '/'
  int line = 0;         ///< 1-based line number in the file

  /// Whether the parameter applies to a flight class.
  /// @param f the flight class
  /// @return true when f is in `flight`
  bool has(FlightClass f) const;
  /// Whether the parameter applies to an engine type.
  /// @param e the engine type
  /// @return true when e is in `engines`
  bool has(EngineType e) const;
  /// Whether the parameter applies to a phase.
  /// @param p the phase
  /// @return true when p is in `phases`
  bool has(GpfPhase p) const;
};

/// Contents of a BADA.GPF file.
struct Gpf {
  /// @var creation_date
  /// Creation date of the file as printed.
  /// @var modification_date
  /// Modification date of the file as printed.
  std::string creation_date, modification_date;
  std::vector<GpfEntry> entries;  ///< every parameter line, in file order

  /// Entries whose name equals `name` (case-insensitive).
  /// @param name a parameter name, e.g. "ang_bank_nom"
  /// @return pointers into `entries`, in file order (empty when none); valid while the Gpf lives
  std::vector<const GpfEntry*> find(const std::string& name) const;
  /// Entries whose name is not one of the section 5 parameters mapped by to_globals().
  /// @return pointers into `entries`, in file order
  std::vector<const GpfEntry*> unknown() const;
};

/// True for the parameter names of section 5 / 6.8 that to_globals() maps (case-insensitive).
/// @param name a parameter name
/// @return whether to_globals() maps it
bool is_known_gpf_parameter(const std::string& name);

/// Parse BADA.GPF text (6.8). Engine classes accept "jet,turbo,piston" and upper-case or abbreviated
/// forms (JET, TURBO, TURBOPROP, TP, PISTON, PIST, "ALL"); phases accept "ld"/"land" for lnd, "ap" for
/// app.
/// @param text the file's contents
/// @param file the name used in errors
/// @return every parameter line with its fields
/// @throws LoadError for an empty file, an unknown line type, a malformed field, no parameter line
///         or a missing "FI" end line
Gpf parse_gpf(const std::string& text, const std::string& file);
/// Read and parse a BADA.GPF file.
/// @param path the file
/// @return the parsed file (parse_gpf())
/// @throws LoadError when the file cannot be read or is malformed
Gpf load_gpf(const std::filesystem::path& path);

/// Map the GPF onto Globals. Parameters absent from the file keep the manual's defaults; each such
/// absence (and each unknown parameter) is appended to `notes` when given.
/// @param gpf the parsed file
/// @param notes where to append the notes (may be null)
/// @return the global parameters in the file's units (ft/s^2, deg, ft, kt)
Globals to_globals(const Gpf& gpf, std::vector<std::string>* notes = nullptr);
/// The GPF that to_globals() maps back onto `g`: the 44 parameter lines of the manual, in its order.
/// @param g the global parameters
/// @param creation_date creation date for the header (may be empty)
/// @param modification_date modification date for the header (may be empty)
/// @return a Gpf for format_gpf()
Gpf gpf_from_globals(const Globals& g, const std::string& creation_date = "", const std::string& modification_date = "");

/// Lower-case name of a phase as in the file ("to", ..., "gnd").
/// @param p the phase
/// @return its name in the file
const char* to_string(GpfPhase p) noexcept;

}  // namespace badatp
