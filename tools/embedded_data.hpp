// The A306 files of data/ (BADA 3.7 manual sections 6.4, 6.5, 6.8, 6.3.2), embedded in the tools.
#pragma once

#include <string>
#include <vector>

namespace badatp::tools {

struct EmbeddedFile {
  const char* name;  ///< file name, e.g. "A306__.OPF"
  const char* text;  ///< file contents
};

const std::vector<EmbeddedFile>& embedded_files();

}  // namespace badatp::tools
