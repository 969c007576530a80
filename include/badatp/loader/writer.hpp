// badatp loader: OPF, APF and GPF writers in the fixed-column BADA layout (so that read -> write ->
// read gives identical values).
#pragma once

#include <filesystem>
#include <string>

#include "badatp/loader/gpf.hpp"
#include "badatp/model.hpp"

namespace badatp {

/// A number in the files' E10.5 form: ".13899E+06"; negatives "-.3885E+02" (4 digits, as real files).
std::string format_e10_5(double v);

std::string format_opf(const Opf& opf);
/// `stem` names the file in its header; empty: the model field of the first speed line.
std::string format_apf(const Apf& apf, const std::string& stem = "");
std::string format_gpf(const Gpf& gpf);

/// Write text to a file; LoadError if it cannot be written.
void write_file(const std::filesystem::path& path, const std::string& text);

}  // namespace badatp
