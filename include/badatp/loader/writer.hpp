/// @file
/// @brief badatp loader: OPF, APF and GPF writers in the fixed-column BADA layout (so that read -> write ->
/// read gives identical values).
#pragma once

#include <filesystem>
#include <string>

#include "badatp/loader/gpf.hpp"
#include "badatp/model/aircraft.hpp"

namespace badatp {

/// A number in the files' E10.5 form: ".13899E+06"; negatives "-.3885E+02" (4 digits, as real files).
/// @param v the value; 0, NaN and ±inf print as ".00000E+00"
/// @return at most 10 characters that read back as v to the printed digits
std::string format_e10_5(double v);

/// The OPF text (6.4) of a model.
/// @param opf the model
/// @return the file's text
std::string format_opf(const Opf& opf);
/// The APF text (6.5) of a model.
/// @param apf the airline procedures
/// @param stem names the file in its header; empty: the model field of the first speed line
/// @return the file's text
std::string format_apf(const Apf& apf, const std::string& stem = "");
/// The BADA.GPF text (6.8) of the parameter lines of `gpf`.
/// @param gpf the parameter lines (e.g. gpf_from_globals())
/// @return the file's text
std::string format_gpf(const Gpf& gpf);

/// Write text to a file; LoadError if it cannot be written.
/// @param path the file, created or truncated
/// @param text the contents, written as bytes
/// @throws LoadError when the file cannot be opened or written
void write_file(const std::filesystem::path& path, const std::string& text);

}  // namespace badatp
