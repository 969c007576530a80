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
#include <string>
#include <thread>
#include <vector>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"
#include "badatp/loader/table_writer.hpp"
#include "cli.hpp"
#include "tool_support.hpp"

namespace fs = std::filesystem;
using namespace badatp;

namespace {

/// The command line, as CLI11 fills it (add_options()).
struct Options {
  std::string bada_dir, out, date, atmosphere = "bada37";
  std::vector<std::string> codes;
  bool all = false, ptd = false;
  double isa_dev = 0, m_low = 0, m_nom = 0, m_high = 0;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--bada-dir", o.bada_dir, "BADA 3 directory (OPF, APF, BADA.GPF, synonym files)");
  app.add_option("--aircraft", o.codes, "aircraft code(s): ICAO designator (via synonyms) or file stem");
  app.add_flag("--all", o.all, "every model of the directory (needs --out DIR); uses all cores");
  app.add_flag("--ptd", o.ptd, "write the PTD instead of the PTF (with --all: both)");
  app.add_option("--isa-dev", o.isa_dev, "temperature deviation from ISA [K]")->check(tools::number_in(-50, 50));
  app.add_option("--atmosphere", o.atmosphere, "atmosphere model: bada37 (manual 3.2) or pressure-altitude")
      ->check(CLI::IsMember({"bada37", "pressure-altitude"}));
  app.add_option("--mass-low", o.m_low, "low mass [kg] (default 1.2 m_min, rounded to kg)")
      ->check(tools::positive_number());
  app.add_option("--mass-nominal", o.m_nom, "nominal mass [kg] (default m_ref)")->check(tools::positive_number());
  app.add_option("--mass-high", o.m_high, "high mass [kg] (default m_max)")->check(tools::positive_number());
  app.add_option("--date", o.date, "creation date in the header, \"Mon DD YYYY\" (default: today)")
      ->check(tools::calendar_date);
  app.add_option("--out", o.out, "output file (one aircraft) or directory (several, --all); default stdout");
  app.set_version_flag("--version", std::string("ptf-generator (badatp) ") + version_string);
}

/// The masses and the atmosphere of the tables.
TableOptions table_options(const Options& o) {
  TableOptions topt;
  topt.mass_low_kg = o.m_low;
  topt.mass_nominal_kg = o.m_nom;
  topt.mass_high_kg = o.m_high;
  topt.env.dT_isa_K = o.isa_dev;
  topt.env.model = o.atmosphere == "bada37" ? AtmosphereModel::Bada37 : AtmosphereModel::PressureAltitude;
  return topt;
}

/// UsageError for a model whose low mass is above its high mass.
void check_masses(const std::vector<tools::LoadedModel>& jobs, const TableOptions& topt) {
  for (const auto& j : jobs) {
    const auto [lo, nominal, hi] = table_masses(j.model.opf, topt);
    if (lo > hi) throw tools::UsageError(fmt::format("{}: low mass {} kg above high mass {} kg", j.stem, lo, hi));
  }
}

/// Whether the tables go into a directory (several outputs) rather than into one file (or standard
/// output); the directory of --out is then created. UsageError for --all without --out.
bool to_directory(const Options& o, std::size_t n_jobs) {
  const bool to_dir = o.all || n_jobs > 1;
  if (to_dir && o.out.empty() && o.all) throw tools::UsageError("--all needs --out DIR");
  if (to_dir && !o.out.empty()) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (!fs::is_directory(o.out, ec)) throw tools::UsageError(fmt::format("--out: cannot create directory '{}'", o.out));
  }
  return to_dir;
}

/// The text of a model's PTF or PTD.
struct Tables {
  const Globals& globals;
  const TableOptions& topt;
  const std::string& date;

  std::string operator()(const tools::LoadedModel& j, bool as_ptd) const {
    const auto table = performance_table(j.model, globals, topt);
    return as_ptd ? format_ptd(j.model, table) : format_ptf(j.model, table, TableHeader{date});
  }
};

/// The tables of every model into the directory of --out: the PTF (with --ptd also the PTD; several
/// models without --all and with --ptd: the PTD only), in parallel over the cores. Each model's error
/// is printed; status 1 when there was one.
int write_directory(const std::vector<tools::LoadedModel>& jobs, const Tables& render, const Options& o,
                    const std::string& tool) {
  std::atomic<std::size_t> next{0};
  std::mutex err_mutex;
  std::vector<std::string> errors;
  auto worker = [&] {
    for (std::size_t k; (k = next++) < jobs.size();) {
      try {
        const auto& j = jobs[k];
        if (!o.all && o.ptd) {
          tools::write_file_atomic(fs::path(o.out) / (j.stem + ".PTD"), render(j, true));
        } else {
          tools::write_file_atomic(fs::path(o.out) / (j.stem + ".PTF"), render(j, false));
          if (o.ptd) tools::write_file_atomic(fs::path(o.out) / (j.stem + ".PTD"), render(j, true));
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
  for (const auto& e : errors) tools::print_error(tool, e);
  return errors.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ptf-generator: BADA 3 PTF/PTD performance tables (BADA 3.7 sections 6.6, 6.7).\n"
               "Without --bada-dir it uses the manual's A306 example embedded from data/.",
               "ptf-generator"};
  Options o;
  add_options(app, o);
  return tools::run_tool(app, argc, argv, [&] {
    if (o.date.empty()) o.date = tools::today();
    const TableOptions topt = table_options(o);
    Globals globals;
    const std::vector<tools::LoadedModel> jobs = tools::load_models(o.bada_dir, o.codes, o.all, globals);
    check_masses(jobs, topt);
    const bool to_dir = to_directory(o, jobs.size());
    const Tables render{globals, topt, o.date};
    if (!to_dir) {
      const std::string text = render(jobs.front(), o.ptd);
      if (o.out.empty()) std::cout << text << std::flush;
      else tools::write_file_atomic(o.out, text);
      return 0;
    }
    if (o.out.empty()) {  // several aircraft to stdout: one after the other
      for (const auto& j : jobs) std::cout << render(j, o.ptd);
      return 0;
    }
    return write_directory(jobs, render, o, app.get_name());
  });
}
