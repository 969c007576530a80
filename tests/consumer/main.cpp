// badatp consumer smoke test: the header-only core (atmosphere, CAS->TAS) and the loader (A306).
// Usage: badatp_consumer [DATA_DIR]   (DATA_DIR holds A306__.OPF and A306__.APF)
#include <badatp/badatp.hpp>
#include <badatp/loader.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "FAILED: %s\n", what);
    ++failures;
  }
}

bool near(double a, double b, double tol) { return std::fabs(a - b) <= tol; }

}  // namespace

int main(int argc, char** argv) {
  using namespace badatp;
  std::printf("badatp %s (%d.%d.%d)\n", version_string, BADATP_VERSION_MAJOR, BADATP_VERSION_MINOR,
              BADATP_VERSION_PATCH);

  // ISA at FL350: T = 218.80 K, p = 23,842 Pa (standard atmosphere tables).
  const Environment isa{};
  const double h = units::fl_to_m(350);
  const Air air = atmosphere(h, isa);
  const double tas = cas_to_tas(units::kt_to_mps(280), air);
  std::printf("FL350 ISA: T=%.2f K p=%.1f Pa rho=%.4f kg/m3 a=%.2f m/s; 280 KCAS = %.1f KTAS (M%.3f)\n", air.T, air.p,
              air.rho, air.a, units::mps_to_kt(tas), tas_to_mach(tas, air));
  check(near(air.T, 218.81, 0.05), "T(FL350)");
  check(near(air.p, 23842.0, 10.0), "p(FL350)");
  check(near(units::mps_to_kt(tas), 471.0, 3.0), "280 KCAS at FL350 in KTAS");
  check(near(tas_to_cas(tas, air), units::kt_to_mps(280), 1e-9), "CAS->TAS->CAS round trip");

  // Loader: the A306 example of the BADA 3.7 manual.
  const std::filesystem::path dir =
      argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::path(BADATP_CONSUMER_DATA_DIR);
  try {
    const Opf opf = load_opf(dir / "A306__.OPF");
    const Apf apf = load_apf(dir / "A306__.APF");
    std::printf("%s: %s, m_ref=%.1f t, VMO=%.0f kt, MMO=%.2f; APF company '%s'\n", opf.actype.c_str(),
                opf.engine_description.c_str(), opf.m_ref_t, opf.vmo_kt, opf.mmo, apf.company.c_str());
    check(opf.actype == "A306__", "OPF actype");
    check(near(opf.m_ref_t, 140.0, 1e-9), "OPF m_ref");
    check(near(opf.vmo_kt, 335.0, 1e-9), "OPF VMO");
  } catch (const LoadError& e) {
    std::fprintf(stderr, "LoadError: %s\n", e.what());
    ++failures;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    ++failures;
  }

  std::printf(failures == 0 ? "consumer OK\n" : "consumer FAILED\n");
  return failures == 0 ? 0 : 1;
}
