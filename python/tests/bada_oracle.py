"""Independent reference arithmetic for the Python tests, typed from the BADA 3.7 User Manual (EEC
report 2009-003; equations cited by number) with the manual's literal numbers: no badatp function
or constant is used (only the OPF/APF values read by the loader). Where EUROCONTROL's demo tables
settle a point the manual leaves open, the comment says "demo tables". The C++ twin is
tests/test_core_oracle.hpp.

Also EUROCONTROL's demo PTD/PTF files read as printed cells, and the comparison of a value with a
printed cell at its own number of decimals. Arrays in, arrays out (numpy), SI unless the name says.
"""

import math
import os
from pathlib import Path

import numpy as np

# 3.1 / 3.2 constants as printed
G = 9.80665          # 3.1-1
R = 287.05287        # 3.1-6
GAMMA = 1.4          # 3.1-6
KAPPA_T = -0.0065    # 3.1-6 [K/m]
T0 = 288.15          # 3.2-3
T_TROP = 216.65      # 3.2-4
P0 = 101325.0        # 3.2-12
RHO0 = P0 / (R * T0)  # (rho0)ISA in 3.2-12/13 as the demo tables need (1.2250000181; printed 1.225)
KT = 1852.0 / 3600.0  # knot [m/s]
FT = 0.3048           # foot [m]
MU = (GAMMA - 1.0) / GAMMA
FPM_TABLES = 196.85   # ft/min per m/s of EUROCONTROL's generator (demo tables; 60/0.3048 breaks a cell)
# Section 5 values as printed
C_TCR = 0.95                                   # 5.5
H_MAX_TO, H_MAX_IC, H_MAX_AP, H_MAX_LD = 400.0, 2000.0, 8000.0, 3000.0  # 5.6 [ft]
C_VMIN, C_VMIN_TO = 1.3, 1.2                   # 5.7
C_RED = {"jet": 0.15, "turboprop": 0.25, "piston": 0.0}  # 5.11
TO, IC, CR, AP, LD = 0, 1, 2, 3, 4             # configuration codes (badatp.CONFIGURATIONS order)


def atmosphere(h_m, dT=0.0):
    """T [K], p [Pa], rho [kg/m3], a [m/s] of 3.2 as printed: 3.2-1 … 3.2-17 (density by 3.2-6/3.2-9)."""
    h = np.asarray(h_m, dtype=float)
    h_trop = 11000.0 + 1000.0 * dT / 6.5                      # 3.2-1
    t0 = T0 + dT                                               # 3.2-2
    rho0 = RHO0 * T0 / t0                                      # 3.2-7
    n = -G / (KAPPA_T * R)                                     # 3.2-15 exponent
    below = h < h_trop
    t_low = t0 - 6.5 * h / 1000.0                              # 3.2-5
    e = np.exp(-(G / (R * T_TROP)) * (h - h_trop))
    T = np.where(below, t_low, T_TROP)                         # 3.2-4
    p = np.where(below, P0 * (np.abs(t_low) / t0) ** n, P0 * (T_TROP / t0) ** n * e)              # 3.2-15/16
    rho = np.where(below, rho0 * (np.abs(t_low) / t0) ** (n - 1.0), rho0 * (T_TROP / t0) ** (n - 1.0) * e)  # 3.2-6/9
    return T, p, rho, np.sqrt(GAMMA * R * T)                   # 3.2-17


def cas2tas(vcas, p, rho):
    """3.2-12: TAS [m/s] from CAS [m/s]."""
    inner = (1.0 + MU / 2.0 * RHO0 / P0 * vcas * vcas) ** (1.0 / MU) - 1.0
    return np.sqrt(2.0 * p / (MU * rho) * ((1.0 + P0 / p * inner) ** MU - 1.0))


def tas2cas(vtas, p, rho):
    """3.2-13: CAS [m/s] from TAS [m/s]."""
    inner = (1.0 + MU / 2.0 * rho / p * vtas * vtas) ** (1.0 / MU) - 1.0
    return np.sqrt(2.0 * P0 / (MU * RHO0) * ((1.0 + p / P0 * inner) ** MU - 1.0))


def crossover_ft(vcas_kt, mach, dT=0.0):
    """Crossover altitude [ft] below the tropopause, 3.2-18 … 3.2-20."""
    a0 = math.sqrt(GAMMA * R * T0)
    v = vcas_kt * KT
    e = GAMMA / (GAMMA - 1.0)
    delta = (((1.0 + (GAMMA - 1.0) / 2.0 * (v / a0) ** 2) ** e - 1.0)
             / ((1.0 + (GAMMA - 1.0) / 2.0 * mach ** 2) ** e - 1.0))  # 3.2-20
    theta = delta ** (-KAPPA_T * R / G)                        # 3.2-19
    return 1000.0 / (FT * 6.5) * ((T0 + dT) * (1.0 - theta))   # 3.2-18


def t_max_climb(opf, h_m, vtas, dT=0.0):
    """Max climb thrust [N]: 3.7-1 … 3.7-3 (h in ft, V in kt), ΔT correction 3.7-4 … 3.7-7."""
    c1, c2, c3, c4, c5 = opf.ctc
    h, v = np.asarray(h_m) / FT, np.asarray(vtas) / KT
    if opf.engine == "jet":
        t = c1 * (1.0 - h / c2 + c3 * h * h)
    elif opf.engine == "turboprop":
        t = c1 * (1.0 - h / c2) / v + c3
    else:
        t = c1 * (1.0 - h / c2) + c3 / v
    c5 = max(0.0, c5)
    return t * (1.0 - min(0.4, max(0.0, (dT - c4) * c5)))


def h_max_act_m(opf, m_kg, dT=0.0):
    """3.5-1 [m] (h_MO when the OPF's h_max is 0)."""
    m = np.asarray(m_kg, dtype=float)
    if opf.h_max_ft == 0.0:
        return np.full_like(m, opf.h_mo_ft * FT)
    h = opf.h_max_ft + opf.g_t_ft_per_K * max(0.0, dT - opf.ctc[3]) + opf.g_w_ft_per_kg * (opf.m_max_t * 1000.0 - m)
    return np.minimum(opf.h_mo_ft, h) * FT


def c_pow_red(opf, h_m, m_kg, dT=0.0):
    """3.8-1 with C_red of 5.11 strictly below 0.8 h_max/act, else C_red = 0."""
    c = np.where(np.asarray(h_m) < 0.8 * h_max_act_m(opf, m_kg, dT), C_RED[opf.engine], 0.0)
    return 1.0 - c * (opf.m_max_t - np.asarray(m_kg) / 1000.0) / (opf.m_max_t - opf.m_min_t)


def non_clean(opf):
    a = opf.aero
    return any(x != 0.0 for x in (a["AP"].cd0, a["AP"].cd2, a["LD"].cd0, a["LD"].cd2, opf.cd0_gear))  # 3.6.1


def drag(opf, config, m_kg, rho, vtas):
    """Drag [N]: C_L 3.6-1 (wings level), C_D 3.6-2 (clean; also TO/IC and every configuration without
    non-clean data), 3.6-3 (AP), 3.6-4 (LD with the gear), D 3.6-5. config: code(s)."""
    a = opf.aero
    cl = 2.0 * np.asarray(m_kg) * G / (rho * vtas * vtas * opf.s_m2)
    cd = a["CR"].cd0 + a["CR"].cd2 * cl * cl
    if non_clean(opf):
        cd = np.where(config == AP, a["AP"].cd0 + a["AP"].cd2 * cl * cl, cd)
        cd = np.where(config == LD, a["LD"].cd0 + opf.cd0_gear + a["LD"].cd2 * cl * cl, cd)
    return cd * rho * vtas * vtas * opf.s_m2 / 2.0


def eta(opf, vtas):
    """3.9-1 (jet), 3.9-2 (turboprop) [kg/(min kN)], V in kt."""
    v = np.asarray(vtas) / KT
    return opf.cf1 * (1.0 + v / opf.cf2) if opf.engine == "jet" else opf.cf1 * (1.0 - v / opf.cf2) * (v / 1000.0)


def f_nom(opf, thrust, vtas):
    """Nominal fuel flow [kg/s], 3.9-3, 3.9-6."""
    if opf.engine == "piston":
        return np.full_like(np.asarray(thrust, dtype=float), opf.cf1 / 60.0)
    return eta(opf, vtas) * thrust / 1000.0 / 60.0


def f_min(opf, h_m):
    """Idle fuel flow [kg/s], 3.9-4 (h in ft), 3.9-7."""
    h = np.asarray(h_m, dtype=float)
    if opf.engine == "piston":
        return np.full_like(h, opf.cf3 / 60.0)
    return opf.cf3 * (1.0 - h / FT / opf.cf4) / 60.0


def f_cr(opf, thrust, vtas):
    """Cruise fuel flow [kg/s], 3.9-5, 3.9-8."""
    if opf.engine == "piston":
        return np.full_like(np.asarray(thrust, dtype=float), opf.cf1 * opf.cfcr / 60.0)
    return eta(opf, vtas) * thrust / 1000.0 * opf.cfcr / 60.0


def f_descent(opf, config, h_m, thrust, vtas):
    """Descent fuel flow [kg/s]: idle in CR; AP/LD nominal on the descent thrust, not below idle (demo
    tables: max(f_min, f_nom)); pistons idle throughout."""
    fmin = f_min(opf, h_m)
    if opf.engine == "piston":
        return fmin
    return np.where(config >= AP, np.maximum(fmin, f_nom(opf, thrust, vtas)), fmin)


def esf(mach, constant_mach, above_trop):
    """Energy share factor at constant speed, 3.1-5 … 3.1-8."""
    kt_term = np.where(above_trop, 0.0, GAMMA * R * KAPPA_T / (2.0 * G) * mach * mach)
    b = 1.0 + (GAMMA - 1.0) / 2.0 * mach * mach
    cas_term = np.where(constant_mach, 0.0, b ** (-1.0 / (GAMMA - 1.0)) * (b ** (GAMMA / (GAMMA - 1.0)) - 1.0))
    return 1.0 / (1.0 + kt_term + cas_term)


def v_min_stall(opf, config, m_kg):
    """V_min [m/s CAS]: 3.5-2 (TO), 3.5-3, (V_stall)_config corrected by 3.4-1. config: code(s)."""
    names = np.array(["TO", "IC", "CR", "AP", "LD"])
    vs = np.array([opf.aero[n].vstall_kt for n in names])[np.asarray(config, dtype=int)]
    cv = np.where(np.asarray(config) == TO, C_VMIN_TO, C_VMIN)
    return cv * vs * KT * np.sqrt(np.asarray(m_kg) / (opf.m_ref_t * 1000.0))


def climb_config(h_m):
    """3.5 (b), 5.6: TO below H_max,TO, IC below H_max,IC, else CR (height above the field)."""
    h = np.asarray(h_m) / FT
    return np.where(h < H_MAX_TO, TO, np.where(h < H_MAX_IC, IC, CR))


def descent_config(opf, h_m, vcas, m_kg):
    """3.5 (b), 5.6: AP below H_max,AP when V < V_min,CR + 10 kt; LD below H_max,LD when V < V_min,AP + 10 kt."""
    h = np.asarray(h_m) / FT
    slow_cr = vcas < v_min_stall(opf, CR, m_kg) + 10.0 * KT
    slow_ap = vcas < v_min_stall(opf, AP, m_kg) + 10.0 * KT
    low = np.where(slow_ap, LD, np.where(slow_cr, AP, CR))
    return np.where(h < H_MAX_LD, low, np.where((h < H_MAX_AP) & slow_cr, AP, CR))


def descent_speed_tie(opf, h_m, vcas, m_kg):
    """The CAS on a threshold of descent_config() (within 1e-9 m/s, an exact tie computed one ulp off)."""
    h = np.asarray(h_m) / FT
    near_cr = np.abs(vcas - (v_min_stall(opf, CR, m_kg) + 10.0 * KT)) <= 1e-9
    near_ap = np.abs(vcas - (v_min_stall(opf, AP, m_kg) + 10.0 * KT)) <= 1e-9
    return ((h < H_MAX_AP) & near_cr) | ((h < H_MAX_LD) & near_ap)


def h_des_m(opf):
    """h_des [m], not below H_max,AP where non-clean data exist (3.7.3 note)."""
    return (max(opf.h_des_ft, H_MAX_AP) if non_clean(opf) else opf.h_des_ft) * FT


def descent_thrust(opf, h_m, config, t_max):
    """3.7-9 above h_des; at or below it 3.7-10 (CR), 3.7-11 (AP), 3.7-12 (LD)."""
    low = np.where(config == LD, opf.ctdes_ld, np.where(config == AP, opf.ctdes_app, opf.ctdes_low))
    return np.where(np.asarray(h_m) > h_des_m(opf), opf.ctdes_high, low) * t_max


def rocd(thrust, drag_N, vtas, m_kg, esf_, cpow=1.0):
    """3.1-4, 3.8-2 [m/s]."""
    return (thrust - drag_N) * vtas * cpow / (m_kg * G) * esf_


def jet_climb_cas_kt(opf, apf, h_m, m_kg, crossover_ft_):
    """Jet climb schedule of 4.1 [kt CAS] (NaN above the crossover: Mach), bands half-open, each
    band capped by the one above (4.1 note), V_stall,TO corrected by 3.4-1."""
    h = np.asarray(h_m) / FT
    vs = C_VMIN * opf.aero["TO"].vstall_kt * math.sqrt(m_kg / (opf.m_ref_t * 1000.0))
    v2 = apf.v_cl2_kt
    v1 = min(apf.v_cl1_kt, 250.0, v2)
    caps = [v2, v1]
    for inc in (80.0, 60.0, 30.0, 10.0, 5.0):  # 4.1-5 … 4.1-1, from the top down
        caps.append(min(vs + inc, caps[-1]))
    v2, v1, b5, b4, b3, b2, b1 = caps
    cas = np.select([h < 1500, h < 3000, h < 4000, h < 5000, h < 6000, h < 10000, h < crossover_ft_],
                    [b1, b2, b3, b4, b5, v1, v2], np.nan)
    return cas


# --- EUROCONTROL's demo tables ------------------------------------------------------------------
DEMO_MODELS = ["GA____", "TP2M__", "J2H___", "J2M___", "J4H___", "BZJT__"]
# PTD columns
PTD_FL, PTD_T, PTD_P, PTD_RHO, PTD_A, PTD_TAS, PTD_CAS, PTD_M, PTD_MASS, PTD_THRUST, PTD_DRAG, PTD_FUEL, PTD_ESF, \
    PTD_ROCD, PTD_TDC, PTD_LAST = range(16)


def demo_dir():
    return Path(os.environ.get("BADATP_DEMO_DIR", ""))


def read_ptd(stem):
    """[(title, is_climb, rows)] of the demo PTD, rows as lists of the 16 printed cells."""
    out = []
    for line in (demo_dir() / f"{stem}.PTD").read_text().splitlines():
        if "CLIMBS" in line or "DESCENTS" in line:
            out.append((line.strip(), "CLIMBS" in line, []))
        else:
            t = line.split()
            if len(t) == 16 and t[0].isdigit():
                out[-1][2].append(t)
    assert len(out) == 4
    return out


def read_ptf(stem):
    """[(FL, cruise cells (4 or none), climb cells (5), descent cells (3))] of the demo PTF."""
    return ptf_rows((demo_dir() / f"{stem}.PTF").read_text())


def ptf_rows(text):
    """[(FL, cruise cells (4 or none), climb cells (5), descent cells (3))] of a PTF's text."""
    out = []
    for line in text.splitlines():
        part = line.split("|")
        if len(part) >= 4 and part[0].strip().isdigit() and part[2].split():
            out.append((int(part[0]), part[1].split(), part[2].split(), part[3].split()))
    assert out
    return out


def prints_as(x, cell):
    """x prints as the cell at its decimals (within half a unit of the last digit; an exact tie either side)."""
    d = len(cell.split(".")[1]) if "." in cell else 0
    return bool(np.isfinite(x)) and abs(x - float(cell)) <= 0.5 * 10.0 ** -d * (1.0 + 1e-9)


class Cells:
    """Cells compared with the printed ones; the differing ones listed in the failure message."""

    def __init__(self):
        self.compared, self.differing = 0, []

    def __call__(self, where, column, x, cell):
        self.compared += 1
        if not prints_as(x, cell):
            self.differing.append(f"{where} {column}: computed {x:.10g}, printed {cell}")

    def check(self, what, at_least=1):
        msg = (f"{what}: {self.compared} cells compared, {len(self.differing)} differ\n  "
               + "\n  ".join(self.differing[:60]))
        assert self.compared >= at_least and not self.differing, msg
