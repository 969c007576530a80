// Shared pieces of the libFuzzer harnesses (tests/fuzz/fuzz_*.cpp).
//
// Contract under test: a reader given arbitrary bytes either returns a result or throws
// badatp::LoadError (with a non-empty message). Any other exception, a crash, a hang, a leak or
// undefined behaviour is a bug: the harness aborts so that libFuzzer keeps the input.
//
// The same translation units are linked either with libFuzzer (BADATP_FUZZ=ON, tests/fuzz/CMakeLists.txt)
// or with replay_main.cpp (every build, tests/fuzz/replay.cmake) to replay tests/fuzz/regressions/.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "badatp/badatp.hpp"
#include "badatp/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace badatp_fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Report a contract violation and abort (libFuzzer saves the input as a crash).
[[noreturn]] inline void violation(const char* harness, const std::string& what) {
  std::fprintf(stderr, "fuzz_%s: contract violation: %s\n", harness, what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void require(bool ok, const char* harness, const std::string& what) {
  if (!ok) violation(harness, what);
}

/// Run `body`; LoadError (with a message) is an accepted outcome, any other exception is a bug.
template <class F>
int run(const char* harness, F&& body) {
  try {
    body();
  } catch (const badatp::LoadError& e) {
    require(e.what() != nullptr && *e.what() != '\0', harness, "LoadError with an empty message");
  } catch (const std::exception& e) {
    violation(harness, std::string("unexpected exception (not badatp::LoadError): ") + e.what());
  } catch (...) {
    violation(harness, "unexpected exception of unknown type");
  }
  return 0;
}

/// Every number of a point calculation is finite.
inline void check_point(const badatp::PointPerformance& p, const char* harness, const std::string& where) {
  const double v[] = {p.h_m,  p.mass_kg, p.air.T,  p.air.p,   p.air.rho, p.air.a,    p.vtas,
                      p.vcas, p.mach,    p.thrust_N, p.drag_N, p.fuel_kgps, p.esf,  p.cpow_red,
                      p.rocd_mps, p.max_cruise_thrust_N};
  static const char* const names[] = {"h", "mass", "T", "p", "rho", "a", "TAS", "CAS", "Mach", "thrust", "drag",
                                      "fuel flow", "ESF", "C_pow,red", "ROCD", "max cruise thrust"};
  for (std::size_t i = 0; i < sizeof v / sizeof v[0]; ++i)
    if (!std::isfinite(v[i])) violation(harness, where + ": " + names[i] + " is not finite");
}

/// Every number of a performance table is finite.
inline void check_table(const badatp::PerformanceTable& t, const char* harness, const std::string& what) {
  for (double m : t.mass_kg) require(std::isfinite(m), harness, what + ": table mass not finite");
  for (const auto& r : t.rows) {
    const std::string at = what + " FL" + std::to_string(r.fl);
    for (int i = 0; i < 3; ++i) {
      check_point(r.climb[static_cast<std::size_t>(i)], harness, at + " climb");
      if (r.has_cruise) check_point(r.cruise[static_cast<std::size_t>(i)], harness, at + " cruise");
    }
    check_point(r.descent, harness, at + " descent");
  }
}

}  // namespace badatp_fuzz
