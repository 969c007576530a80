// ptf-generator: BADA 3 Performance Table File (PTF, BADA 3.7 section 6.6) and Performance Table Data
// (PTD, 6.7) of one or more aircraft, in the layout of EUROCONTROL's files.
//
// Exit status (tools::run_tool): 0 success, 1 a model failed to load or a file could not be written,
// 2 usage errors (unknown option, bad option value, unreadable directory, unknown aircraft code, bad
// --date).
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <iostream>
#include <mutex>
#include <thread>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/table_writer.hpp"
#include "cli.hpp"
#include "tool_support.hpp"

namespace fs = std::filesystem;
using namespace badatp;

int main(int argc, char** argv) {
  CLI::App app{"ptf-generator: BADA 3 PTF/PTD performance tables (BADA 3.7 sections 6.6, 6.7).\n"
               "Without --bada-dir it uses the manual's A306 example embedded from data/.",
               "ptf-generator"};
  std::string bada_dir, out, date, atmosphere = "bada37";
  std::vector<std::string> codes;
  bool all = false, ptd = false;
  double isa_dev = 0, m_low = 0, m_nom = 0, m_high = 0;
  app.add_option("--bada-dir", bada_dir, "BADA 3 directory (OPF, APF, BADA.GPF, synonym files)");
  app.add_option("--aircraft", codes, "aircraft code(s): ICAO designator (via synonyms) or file stem");
  app.add_flag("--all", all, "every model of the directory (needs --out DIR); uses all cores");
  app.add_flag("--ptd", ptd, "write the PTD instead of the PTF (with --all: both)");
  app.add_option("--isa-dev", isa_dev, "temperature deviation from ISA [K]")->check(tools::number_in(-50, 50));
  app.add_option("--atmosphere", atmosphere, "atmosphere model: bada37 (manual 3.2) or pressure-altitude")
      ->check(CLI::IsMember({"bada37", "pressure-altitude"}));
  app.add_option("--mass-low", m_low, "low mass [kg] (default 1.2 m_min, rounded to kg)")
      ->check(tools::positive_number());
  app.add_option("--mass-nominal", m_nom, "nominal mass [kg] (default m_ref)")->check(tools::positive_number());
  app.add_option("--mass-high", m_high, "high mass [kg] (default m_max)")->check(tools::positive_number());
  app.add_option("--date", date, "creation date in the header, \"Mon DD YYYY\" (default: today)")
      ->check(tools::calendar_date);
  app.add_option("--out", out, "output file (one aircraft) or directory (several, --all); default stdout");
  app.set_version_flag("--version", std::string("ptf-generator (badatp) ") + version_string);
  return tools::run_tool(app, argc, argv, [&] {
    if (date.empty()) date = tools::today();
    TableOptions topt;
    topt.mass_low_kg = m_low;
    topt.mass_nominal_kg = m_nom;
    topt.mass_high_kg = m_high;
    topt.env.dT_isa_K = isa_dev;
    topt.env.model = atmosphere == "bada37" ? AtmosphereModel::Bada37 : AtmosphereModel::PressureAltitude;

    Globals globals;
    const std::vector<tools::LoadedModel> jobs = tools::load_models(bada_dir, codes, all, globals);
    for (const auto& j : jobs) {
      const auto [lo, nominal, hi] = table_masses(j.model.opf, topt);
      if (lo > hi) throw tools::UsageError(fmt::format("{}: low mass {} kg above high mass {} kg", j.stem, lo, hi));
    }

    // Several outputs go into a directory; one output into a file (or stdout).
    const bool to_dir = all || jobs.size() > 1;
    if (to_dir && out.empty() && all) throw tools::UsageError("--all needs --out DIR");
    if (to_dir && !out.empty()) {
      std::error_code ec;
      fs::create_directories(out, ec);
      if (!fs::is_directory(out, ec)) throw tools::UsageError(fmt::format("--out: cannot create directory '{}'", out));
    }

    auto render = [&](const tools::LoadedModel& j, bool as_ptd) {
      const auto table = performance_table(j.model, globals, topt);
      return as_ptd ? format_ptd(j.model, table) : format_ptf(j.model, table, TableHeader{date});
    };

    if (!to_dir) {
      const std::string text = render(jobs.front(), ptd);
      if (out.empty()) std::cout << text << std::flush;
      else tools::write_file_atomic(out, text);
      return 0;
    }
    if (out.empty()) {  // several aircraft to stdout: one after the other
      for (const auto& j : jobs) std::cout << render(j, ptd);
      return 0;
    }
    // --all / several: PTF (and with --ptd also PTD) per model, in parallel over the cores.
    std::atomic<std::size_t> next{0};
    std::mutex err_mutex;
    std::vector<std::string> errors;
    auto worker = [&] {
      for (std::size_t k; (k = next++) < jobs.size();) {
        try {
          const auto& j = jobs[k];
          if (!all && ptd) {
            tools::write_file_atomic(fs::path(out) / (j.stem + ".PTD"), render(j, true));
          } else {
            tools::write_file_atomic(fs::path(out) / (j.stem + ".PTF"), render(j, false));
            if (ptd) tools::write_file_atomic(fs::path(out) / (j.stem + ".PTD"), render(j, true));
          }
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(err_mutex);
          errors.push_back(e.what());
        }
      }
    };
    const unsigned n = std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(),
                                                       static_cast<unsigned>(jobs.size())));
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < n; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    for (const auto& e : errors) tools::print_error(app.get_name(), e);
    return errors.empty() ? 0 : 1;
  });
}
