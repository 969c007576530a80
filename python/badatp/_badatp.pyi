"""
badatp's C++ core (BADA 3.7 models, tables, trajectories, fleets); use the package badatp.
"""

# Type stubs of badatp._badatp (the nanobind module), written by nanobind.stubgen from the built module
# and edited (imports, exception classes, return types of the dict and id results). python/tests/test_stubs.py
# checks that they name what the module has.
import os
from collections.abc import Mapping, Sequence
from typing import Annotated, Any

import numpy
from numpy.typing import ArrayLike, NDArray

from ._results import Air, PointPerformance, Prediction

__version__: str


class LoadError(Exception):
    """A BADA file, a flight plan or a GRIB file that cannot be read, or an unknown aircraft code."""

    file: str | None
    line: int | None
    columns: tuple[int, int] | None
    field: str | None
    expected: str | None
    found: str | None
    suggestions: list[str]


class PredictionError(RuntimeError):
    """No complete profile exists; the message gives the reason."""


class FlightPlanError(ValueError):
    """A flight plan that the aircraft cannot fly."""

    field: str
    file: str | None
    line: int | None
    column: int | None


class AeroConfig:
    """One aerodynamic configuration line of the OPF (6.4.5), read-only."""

    @property
    def phase(self) -> str:
        """'CR', 'IC', 'TO', 'AP' or 'LD'"""

    @property
    def name(self) -> str:
        """flap setting name, e.g. 'Clean'"""

    @property
    def vstall_kt(self) -> float:
        """stall speed (V_stall)_i [kt CAS]"""

    @property
    def cd0(self) -> float:
        """parasitic drag coefficient C_D0,i [-]"""

    @property
    def cd2(self) -> float:
        """induced drag coefficient C_D2,i [-]"""

    def __repr__(self) -> str: ...

class OPF:
    """
    The Operations Performance File of a model (BADA 3.7 section 6.4) in the file's units (t, kt, ft, m^2), read-only.
    """

    @property
    def actype(self) -> str:
        """model code, e.g. 'A306__'"""

    @property
    def engine_description(self) -> str:
        """comment line after the Actype line"""

    @property
    def n_engines(self) -> int:
        """number of engines"""

    @property
    def engine(self) -> str:
        """'jet', 'turboprop' or 'piston'"""

    @property
    def wake(self) -> str:
        """wake category 'H', 'M', 'L' (or 'J')"""

    @property
    def m_ref_t(self) -> float:
        """reference mass m_ref [t]"""

    @property
    def m_min_t(self) -> float:
        """minimum mass m_min [t]"""

    @property
    def m_max_t(self) -> float:
        """maximum mass m_max [t]"""

    @property
    def m_pyld_t(self) -> float:
        """maximum payload m_pyld [t]"""

    @property
    def g_w_ft_per_kg(self) -> float:
        """weight gradient on the maximum altitude G_w [ft/kg]"""

    @property
    def vmo_kt(self) -> float:
        """maximum operating speed V_MO [kt CAS]"""

    @property
    def mmo(self) -> float:
        """maximum operating Mach number M_MO [-]"""

    @property
    def h_mo_ft(self) -> float:
        """maximum operating altitude h_MO [ft]"""

    @property
    def h_max_ft(self) -> float:
        """maximum altitude at MTOW and ISA h_max [ft] (0: h_MO)"""

    @property
    def g_t_ft_per_K(self) -> float:
        """temperature gradient on the maximum altitude G_t [ft/K]"""

    @property
    def n_drag_data_sets(self) -> int:
        """'ndrst'"""

    @property
    def s_m2(self) -> float:
        """reference wing surface area S [m^2]"""

    @property
    def c_lbo(self) -> float:
        """buffet onset lift coefficient C_Lbo(M=0) [-] (jets)"""

    @property
    def k_buffet(self) -> float:
        """buffeting gradient k [-] (jets)"""

    @property
    def cm16(self) -> float:
        """CM16 [-] (unused by the model)"""

    @property
    def config(self) -> tuple[AeroConfig, AeroConfig, AeroConfig, AeroConfig, AeroConfig]:
        """
        the five aerodynamic configuration lines, in file order CR, IC, TO, AP, LD (AeroConfig)
        """

    @property
    def aero(self) -> dict[str, AeroConfig]:
        """the configuration lines by phase: {'CR': AeroConfig, ...}"""

    @property
    def cd0_gear(self) -> float:
        """C_D0,deltaLDG [-]: parasitic drag of the landing gear"""

    @property
    def cd2_gear(self) -> float:
        """second number of the gear DOWN line [-] (unused)"""

    @property
    def cd0_spoiler(self) -> float:
        """C_D0 of the spoiler line [-] (unused)"""

    @property
    def cd2_spoiler(self) -> float:
        """C_D2 of the spoiler line [-] (unused)"""

    @property
    def cd0_brakes(self) -> float:
        """C_D0 of the brakes line [-] (unused)"""

    @property
    def cd2_brakes(self) -> float:
        """C_D2 of the brakes line [-] (unused)"""

    @property
    def ctc(self) -> tuple[float, float, float, float, float]:
        """
        max climb thrust coefficients (C_Tc,1 .. C_Tc,5): [N] or [kt N], [ft], [1/ft^2] or [N] or [kt N], [K], [1/K]
        """

    @property
    def ctdes_low(self) -> float:
        """low altitude descent thrust coefficient C_Tdes,low [-]"""

    @property
    def ctdes_high(self) -> float:
        """high altitude descent thrust coefficient C_Tdes,high [-]"""

    @property
    def h_des_ft(self) -> float:
        """transition altitude of the descent thrust h_des [ft]"""

    @property
    def ctdes_app(self) -> float:
        """approach thrust coefficient C_Tdes,app [-]"""

    @property
    def ctdes_ld(self) -> float:
        """landing thrust coefficient C_Tdes,ld [-]"""

    @property
    def v_des_ref_kt(self) -> float:
        """reference descent speed V_des,ref [kt CAS]"""

    @property
    def m_des_ref(self) -> float:
        """reference descent Mach number M_des,ref [-]"""

    @property
    def cf1(self) -> float:
        """
        thrust specific fuel consumption C_f1 [kg/(min kN)] (jet), [kg/(min kN kt)] (turboprop), [kg/min] (piston)
        """

    @property
    def cf2(self) -> float:
        """thrust specific fuel consumption C_f2 [kt]"""

    @property
    def cf3(self) -> float:
        """descent fuel flow C_f3 [kg/min]"""

    @property
    def cf4(self) -> float:
        """descent fuel flow C_f4 [ft]"""

    @property
    def cfcr(self) -> float:
        """cruise fuel flow correction C_fcr [-]"""

    @property
    def tol_m(self) -> float:
        """take-off length [m]"""

    @property
    def ldl_m(self) -> float:
        """landing length [m]"""

    @property
    def span_m(self) -> float:
        """wingspan [m]"""

    @property
    def length_m(self) -> float:
        """length [m]"""

    @property
    def creation_date(self) -> str:
        """creation date as printed"""

    @property
    def modification_date(self) -> str:
        """modification date as printed"""

    def __repr__(self) -> str: ...

class ApfSpeeds:
    """One mass class line of the APF (6.5.2): CAS [kt], Mach [-]; read-only."""

    @property
    def version(self) -> str:
        """version field, e.g. '100'"""

    @property
    def engine(self) -> str:
        """engine field (may be blank)"""

    @property
    def mass_class(self) -> str:
        """'LO', 'AV' or 'HI'"""

    @property
    def v_cl1_kt(self) -> float:
        """climb CAS below 10,000 ft [kt]"""

    @property
    def v_cl2_kt(self) -> float:
        """climb CAS from 10,000 ft to the crossover [kt]"""

    @property
    def m_cl(self) -> float:
        """climb Mach [-]"""

    @property
    def v_cr1_kt(self) -> float:
        """cruise CAS V1 [kt]"""

    @property
    def v_cr2_kt(self) -> float:
        """cruise CAS V2 [kt]"""

    @property
    def m_cr(self) -> float:
        """cruise Mach [-]"""

    @property
    def m_des(self) -> float:
        """descent Mach [-]"""

    @property
    def v_des2_kt(self) -> float:
        """descent CAS V2 [kt]"""

    @property
    def v_des1_kt(self) -> float:
        """descent CAS V1 [kt]"""

    @property
    def model(self) -> str:
        """OPF stem referenced"""

    def __repr__(self) -> str: ...

class ApfCompany:
    """A company block of the APF (6.5.2), read-only."""

    @property
    def code3(self) -> str:
        """three-letter company code"""

    @property
    def code2(self) -> str:
        """two-letter company code"""

    @property
    def name(self) -> str:
        """company name"""

    @property
    def speeds(self) -> tuple[ApfSpeeds, ApfSpeeds, ApfSpeeds]:
        """(LO, AV, HI) ApfSpeeds"""

class APF:
    """
    The Airline Procedures File of a model (BADA 3.7 section 6.5), read-only.
    """

    @property
    def company(self) -> str:
        """company name of the first company block"""

    @property
    def mass_range_comment(self) -> str:
        """the 'LO= ... / AV= ... / HI= ...' comment line"""

    @property
    def speeds(self) -> tuple[ApfSpeeds, ApfSpeeds, ApfSpeeds]:
        """(LO, AV, HI) ApfSpeeds of the first company block"""

    @property
    def nominal(self) -> ApfSpeeds:
        """the AV line: the speeds the model flies"""

    @property
    def other_companies(self) -> list[ApfCompany]:
        """further company blocks (ApfCompany)"""

    @property
    def creation_date(self) -> str:
        """creation date as printed"""

    @property
    def modification_date(self) -> str:
        """modification date as printed"""

    def __repr__(self) -> str: ...

class Globals:
    """
    The global aircraft parameters of BADA.GPF (section 5) in the file's units (ft/s^2, deg, ft, kt), read-only.
    """

    @property
    def a_l_max_civ_fps2(self) -> float:
        """maximum longitudinal acceleration [ft/s^2] (5.2)"""

    @property
    def a_n_max_civ_fps2(self) -> float:
        """maximum normal acceleration [ft/s^2] (5.2)"""

    @property
    def phi_nom_civ_to_ld_deg(self) -> float:
        """nominal bank, civil, take-off and landing [deg]"""

    @property
    def phi_nom_civ_others_deg(self) -> float:
        """nominal bank, civil, other phases [deg]"""

    @property
    def phi_nom_mil_deg(self) -> float:
        """nominal bank, military [deg]"""

    @property
    def phi_max_civ_to_ld_deg(self) -> float:
        """maximum bank, civil, take-off and landing [deg]"""

    @property
    def phi_max_civ_hold_deg(self) -> float:
        """maximum bank, civil, holding [deg]"""

    @property
    def phi_max_civ_others_deg(self) -> float:
        """maximum bank, civil, other phases [deg]"""

    @property
    def phi_max_mil_deg(self) -> float:
        """maximum bank, military [deg]"""

    @property
    def c_des_exp(self) -> float:
        """expedited descent drag factor C_des,exp [-] (5.4)"""

    @property
    def c_th_to(self) -> float:
        """take-off thrust coefficient C_th,to [-] (unused since BADA 3.0)"""

    @property
    def c_tcr(self) -> float:
        """maximum cruise thrust coefficient C_Tcr [-] (5.5)"""

    @property
    def h_max_to_ft(self) -> float:
        """H_max,TO [ft] (5.6)"""

    @property
    def h_max_ic_ft(self) -> float:
        """H_max,IC [ft]"""

    @property
    def h_max_ap_ft(self) -> float:
        """H_max,AP [ft]"""

    @property
    def h_max_ld_ft(self) -> float:
        """H_max,LD [ft]"""

    @property
    def c_vmin_to(self) -> float:
        """minimum speed coefficient in take-off C_Vmin,TO [-] (5.7)"""

    @property
    def c_vmin(self) -> float:
        """minimum speed coefficient C_Vmin [-]"""

    @property
    def v_dcl_kt(self) -> tuple[float, ...]:
        """climb speed increments V_dCL,1..8 [kt CAS] (5.8)"""

    @property
    def v_ddes_kt(self) -> tuple[float, ...]:
        """descent speed increments V_dDES,1..7 [kt CAS]"""

    @property
    def v_hold1_kt(self) -> float:
        """holding speed below FL140 [kt CAS] (5.9)"""

    @property
    def v_hold2_kt(self) -> float:
        """holding speed FL140-FL200 [kt CAS]"""

    @property
    def v_hold3_kt(self) -> float:
        """holding speed FL200-FL340 [kt CAS]"""

    @property
    def m_hold4(self) -> float:
        """holding Mach above FL340 [-]"""

    @property
    def v_backtrack_kt(self) -> float:
        """runway backtrack speed [kt] (5.10)"""

    @property
    def v_taxi_kt(self) -> float:
        """taxi speed [kt]"""

    @property
    def v_apron_kt(self) -> float:
        """apron speed [kt]"""

    @property
    def v_gate_kt(self) -> float:
        """gate speed [kt]"""

    @property
    def c_red_turbo(self) -> float:
        """reduced climb power coefficient, turboprops [-] (5.11)"""

    @property
    def c_red_piston(self) -> float:
        """reduced climb power coefficient, pistons [-]"""

    @property
    def c_red_jet(self) -> float:
        """reduced climb power coefficient, jets [-]"""

    def __repr__(self) -> str: ...

class Aircraft:
    """
    An aircraft model (OPF and APF) with the global parameters of its database; made by Database.load().
    Its methods evaluate the C++ core: point_performance(), ptf(), ptd(), predict().
    """

    @property
    def code(self) -> str:
        """the code as given to Database.load()"""

    @property
    def stem(self) -> str:
        """the model's file stem, e.g. 'A306__'"""

    @property
    def resolved_by(self) -> str:
        """how the code was resolved, e.g. 'ICAO designator in SYNONYM.NEW'"""

    @property
    def via(self) -> str:
        """synonym file and line, e.g. 'SYNONYM.NEW:23' ('' for a file stem)"""

    @property
    def warnings(self) -> list[str]:
        """non-fatal findings of the OPF and APF readers and checks"""

    @property
    def opf(self) -> OPF:
        """the OPF values (OPF, file units)"""

    @property
    def apf(self) -> APF:
        """the APF values (APF)"""

    @property
    def globals(self) -> Globals:
        """the global parameters of the database (Globals)"""

    @property
    def engine(self) -> str:
        """'jet', 'turboprop' or 'piston'"""

    def __repr__(self) -> str: ...

    def point_performance(self, phase: str, h_m: ArrayLike, mass_kg: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> PointPerformance:
        """
        Point performance of phase 'climb', 'cruise' or 'descent' on the airline-procedure speed schedule at
        altitudes h_m [m] and masses mass_kg [kg] (> 0), as in the PTF/PTD (6.6 note j: max climb thrust with
        reduced power in climb, thrust = drag in cruise, descent thrust by h_des and configuration; field
        elevation 0). h_m, mass_kg and isa_dev_K [K] broadcast; the batch kernel evaluates every condition in
        one call, bit for bit the scalar C++ point_performance(), without the GIL.

        Returns PointPerformance of arrays of the broadcast shape: vcas, vtas [m/s], mach [-], thrust_N,
        drag_N [N], fuel_kgps [kg/s], rocd_mps [m/s], esf [-], cpow_red [-], config (int32: TO 0, IC 1, CR 2,
        AP 3, LD 4), T_K [K], p_Pa [Pa], rho_kgm3 [kg/m^3], a_mps [m/s]. ValueError for NaN or infinite
        altitudes or ΔT, masses that are not positive, an unknown phase or model.
        """

    def ptf(self, isa_dev_K: float = 0.0, model: str = 'bada37', mass_low_kg: float | None = None, mass_nominal_kg: float | None = None, mass_high_kg: float | None = None, date: str | None = None) -> str:
        """
        The Performance Table File (BADA 3.7 section 6.6) as text, byte for byte what ptf-generator writes
        with the same options. isa_dev_K: temperature deviation from ISA [K]; model: 'bada37' or 'pressure-altitude';
        mass_low_kg, mass_nominal_kg, mass_high_kg: the table's masses [kg] (None: 1.2 m_min rounded to kg, m_ref, m_max).
        date: the header's creation date "Mon DD YYYY" (None: today's UTC date, as ptf-generator).
        """

    def ptd(self, isa_dev_K: float = 0.0, model: str = 'bada37', mass_low_kg: float | None = None, mass_nominal_kg: float | None = None, mass_high_kg: float | None = None) -> str:
        """
        The Performance Table Data (BADA 3.7 section 6.7) as text, byte for byte what ptf-generator --ptd
        writes with the same options. isa_dev_K: temperature deviation from ISA [K]; model: 'bada37' or 'pressure-altitude';
        mass_low_kg, mass_nominal_kg, mass_high_kg: the table's masses [kg] (None: 1.2 m_min rounded to kg, m_ref, m_max).
        """

    def predict_from_state(self, h_m: float, *, t_s: float = 0.0, vtas_mps: float | None = None, vcas_mps: float | None = None, mach: float | None = None, ground_speed_mps: float | None = None, track_deg: float | None = None, wind_east_mps: float = 0.0, wind_north_mps: float = 0.0, rocd_mps: float = 0.0, lat_deg: float | None = None, lon_deg: float | None = None, mass_kg: float | None = None, cruise_fl: float | None = None, distance_nm: float | None = None, flight_plan: str | os.PathLike[str] | Mapping[str, Any] | None = None, isa_dev_K: float | None = None, wind: float | Mapping[str, Any] | None = None, weather: Weather | str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None, weather_time: str | float | None = None, speeds: Mapping[str, Mapping[str, float]] | None = None, horizon_s: float | None = None, dt: float = 1.0, model: str | None = None, reduced_power: bool = True, expedited_descent: bool = False, short_distance: str = 'adapt') -> Prediction:
        """
        Predict from an observed airborne state: h_m pressure altitude [m], one airspeed (vtas_mps, else vcas_mps,
        else mach, else ground_speed_mps with track_deg and the wind wind_east_mps/wind_north_mps [m/s]), rocd_mps
        the vertical rate [m/s], t_s the observation's time [s] (the samples continue it), lat_deg/lon_deg (needed
        with a flight plan: it is joined at its next waypoint), mass_kg (None: m_ref). What remains of the intent:
        cruise_fl the cleared level (None: the highest reachable, or the altitude held), distance_nm the remaining
        distance or flight_plan (as Aircraft.predict; neither: the level is held, a finite horizon_s is needed),
        isa_dev_K, wind, weather, weather_time (the observation's time on the field's clock), speeds (APF overrides
        {'climb'|'cruise'|'descent': {'v1_kt', 'v2_kt', 'mach'}}, e.g. the observed CAS/Mach). The phase: at the
        cleared level (+-300 ft) cruise, below it climb, above it a descent to it, descending (< -300 fpm) towards
        the destination the descent; the aircraft joins its schedule from the observed speed. horizon_s: stop
        that long after the observation (None: at the landing). short_distance: a remaining distance shorter than
        the profile needs: 'adapt' (a climb levels off at the observed altitude; if that is still too long, or not
        climbing, the descent starts at the state and may land beyond the destination; the Prediction's note says
        which) or 'raise' (PredictionError, as Aircraft.predict). Returns a Prediction; ValueError naming the field,
        the value and the allowed range for a state or request that cannot be flown.
        """

    def estimate_mass(self, t_s: ArrayLike, h_m: ArrayLike, vtas_mps: ArrayLike, rocd_mps: ArrayLike, dv_dt_mps2: ArrayLike, phase: str = 'climb', isa_dev_K: ArrayLike | None = None, h_field_m: float = 0.0, reduced_power: bool = True, model: str = 'bada37', start: int = 0, stop: int | None = None) -> dict[str, Any]:
        """
        The mass [kg] that explains the energy rate of points [start, stop) of an observed, smoothed track
        (t_s [s], pressure altitude h_m [m], TAS [m/s], rate of climb [m/s], TAS rate [m/s^2]; isa_dev_K a
        number or one per point) in phase 'climb' (max climb thrust, reduced power) or 'descent' (the descent
        thrust of the configuration): the least-squares fit of the model's rate of climb at the observed TAS
        and TAS rate, within [m_min, m_max]. Returns {'mass_kg', 'bound' (-1 on m_min, +1 on m_max, 0 inside),
        'rms_mps', 'points'}.
        """

    def fuel_along_track(self, t_s: ArrayLike, h_m: ArrayLike, vtas_mps: ArrayLike, rocd_mps: ArrayLike, dv_dt_mps2: ArrayLike, initial_mass_kg: float, isa_dev_K: ArrayLike | None = None, h_departure_m: float = 0.0, h_destination_m: float = 0.0, level_vs_mps: float = 1.524, model: str = 'bada37') -> dict[str, NDArray[Any]]:
        """
        Thrust, drag, fuel flow and mass along an observed track (no prediction): the thrust the observed rates
        need (the energy equation), the drag of the configuration of 3.5, the fuel flow of 3.9 on it (cruise flow
        in level flight, within +-level_vs_mps; never below idle), the mass from initial_mass_kg less the fuel
        burnt. Any mass is accepted (flags bit 0: outside [m_min, m_max]; bit 1: thrust above max climb; bit 2:
        idle flow). Returns arrays mass_kg, thrust_N, drag_N, fuel_flow_kgps, fuel_kg (burnt so far), phase
        (0 climb, 1 level, 2 descent), config, flags.
        """

    def predict(self, cruise_fl: float | None = None, distance_nm: float | None = None, mass_kg: float | None = None, dt: float = 1.0, isa_dev_K: float | None = None, wind: float | Mapping[str, Any] | None = None, flight_plan: str | os.PathLike[str] | Mapping[str, Any] | None = None, weather: Weather | str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None, weather_time: str | float | None = None, model: str | None = None, reduced_power: bool = True, expedited_descent: bool = False, short_distance: str = 'adapt') -> Prediction:
        """
        Predict a whole flight (climb, cruise, descent; fixed-step RK4 of step dt [s]) with the top of descent
        solved so that it lands at the destination.

        Over a distance: distance_nm [NM] (required), cruise_fl [FL] (None or <= 0: the highest reachable),
        mass_kg take-off mass [kg] (None: m_ref; within [m_min, m_max]), isa_dev_K [K] (None: 0), wind: a tailwind
        [m/s] (negative: headwind) or {'h_m': [...], 'tailwind_mps': [...]} (a table by altitude).

        On a route: flight_plan, a JSON file of the layout of data/flight_plans or a dict of it (its 'aircraft' is
        not used: the route is flown by this aircraft); cruise_fl, mass_kg, isa_dev_K (None: the plan's) and wind
        {'from_deg': [deg true], 'speed_mps': [m/s]} override the plan's. weather: GRIB file(s) or a Weather
        (read_weather()), its wind and temperature read along the route; weather_time: the take-off time, ISO 8601
        UTC ('2026-12-16T06:00Z') or seconds since 1970 (None: the field's first time).

        model: 'bada37' or 'pressure-altitude' (None: 'pressure-altitude' with weather, else 'bada37');
        reduced_power: reduced climb power (3.8); expedited_descent:
        descent drag x C_des,exp (5.4). short_distance: a distance too short for the climb to the cruise level and
        the descent, 'adapt' (the highest flight level that fits is flown: Prediction.level_lowered, the note, the
        sample flag badatp.FLAG_LEVEL_LOWERED) or 'raise' (PredictionError). Returns a Prediction. Raises ValueError
        for bad arguments (the core's checks included), FlightPlanError for a plan the aircraft cannot fly,
        LoadError for an unreadable plan or GRIB file, PredictionError when no complete profile exists.
        """

class Database:
    """
    A BADA 3 release directory: BADA.GPF, the synonym files and the OPF/APF files of its models.
    """

    def __init__(self, path: str | os.PathLike[str] | None = None) -> None:
        """
        Open a BADA 3 directory (None: the manual's A306 example carried by the package, badatp.DATA_DIR).

        Raises LoadError when the directory cannot be read, has no BADA.GPF, or a synonym file is malformed.
        """

    @property
    def path(self) -> str:
        """the directory"""

    def codes(self) -> list[str]:
        """
        Every code the database knows (file stems, ICAO designators of the synonym files, old codes), upper-case, sorted.
        """

    def models(self) -> list[str]:
        """The file stems of the models with an OPF, sorted."""

    def load(self, code: str) -> Aircraft:
        """
        Load a model: an ICAO designator (through the synonym files), a file stem ('A306__') or an old code,
        case-insensitive. Raises LoadError for an unknown code (its suggestions are the closest known codes)
        or a malformed file (file, line, columns and field named).
        """

    @property
    def globals(self) -> Globals:
        """the global parameters of BADA.GPF (Globals)"""

    @property
    def globals_notes(self) -> list[str]:
        """
        notes of the GPF mapping (parameters missing from the file, unknown names)
        """

    def __contains__(self, arg: str, /) -> bool: ...

    def __repr__(self) -> str: ...

class Weather:
    """
    A GRIB weather field (u, v, t on pressure levels) read by read_weather(); give it to Aircraft.predict(weather=...) or Fleet.add(weather=...).
    """

    @property
    def files(self) -> list[str]:
        """the files read"""

    @property
    def notes(self) -> list[str]:
        """what was left out and why"""

    @property
    def times_s(self) -> list[float]:
        """the field's times [s since 1970-01-01T00:00Z], increasing"""

    @property
    def times(self) -> list[str]:
        """the field's times as ISO 8601 UTC text"""

    @property
    def levels_Pa(self) -> list[float]:
        """the pressure levels [Pa], decreasing"""

    @property
    def extent(self) -> str:
        """the field's extent as text"""

    @property
    def messages_used(self) -> int:
        """u, v and t messages used"""

    @property
    def messages_skipped(self) -> int:
        """messages not used"""

    def __repr__(self) -> str: ...

def geodesic_direct(lat_deg: float, lon_deg: float, azimuth_deg: float, distance_m: float) -> tuple[float, float, float]:
    """
    The point distance_m [m] from (lat_deg, lon_deg) [deg] on the WGS84 geodesic of initial azimuth
    azimuth_deg [deg true] (GeographicLib's direct problem): (lat [deg], lon [deg], azimuth there [deg]).
    """

def read_weather(files: str | os.PathLike[str] | Sequence[str | os.PathLike[str]]) -> Weather:
    """
    Read u, v and t on pressure levels from GRIB2/GRIB1 files (ecCodes) into one weather field.
    Raises LoadError naming the file and message for an unreadable or unsupported file.
    """

def atmosphere(h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> Air:
    """
    The air at altitude h_m [m] with temperature deviation isa_dev_K [K] (BADA 3.7 section 3.2).

    model: 'bada37' (the manual as printed: the pressure profile moves with the temperature deviation) or
    'pressure-altitude' (h_m is pressure altitude; T = T_ISA(h) + isa_dev_K). Arguments broadcast (NumPy
    rules); NaN altitudes give NaN. Returns Air(T_K [K], p_Pa [Pa], rho_kgm3 [kg/m^3], a_mps [m/s]).
    """

def cas_to_tas(vcas_mps: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]:
    """
    True airspeed [m/s] from calibrated airspeed vcas_mps [m/s] at altitude h_m [m] (eq. 3.2-12).
    """

def tas_to_cas(vtas_mps: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]:
    """
    Calibrated airspeed [m/s] from true airspeed vtas_mps [m/s] at altitude h_m [m] (eq. 3.2-13).
    """

def mach_to_tas(mach: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]:
    """
    True airspeed [m/s] from Mach number [-] at altitude h_m [m] (eq. 3.2-17).
    """

def tas_to_mach(vtas_mps: ArrayLike, h_m: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]:
    """Mach number [-] from true airspeed vtas_mps [m/s] at altitude h_m [m]."""

def crossover_altitude(vcas_mps: ArrayLike, mach: ArrayLike, isa_dev_K: ArrayLike = 0.0, model: str = 'bada37') -> NDArray[numpy.float64]:
    """
    Crossover (CAS/Mach transition) altitude [m] of calibrated airspeed vcas_mps [m/s] (> 0) and Mach [-] (> 0)
    (section 3.2 (g)).
    """

class Fleet:
    """
    Aircraft of any mix of types stepped together by one fixed step (badatp::Fleet: a vectorised kernel with
    the scalar step's physics, bit for bit the C++ step()).

    The state arrays (t_s, dist_m, h_m, vtas, mass_kg, fuel_kg, cruise_h_m, tod_m, lat_deg, lon_deg,
    track_deg, heading_deg: float64; phase, config: int32; flags: uint32) are NumPy views of the fleet's
    own arrays, without a copy, in the order of `ids`; step() updates them in place. A view is valid
    until the next add() or remove() (which may move or reorder the arrays; Fleet(capacity) reserves
    room so that adding does not move them): take the views again after either. Elements may be written
    between steps (the next step re-derives that aircraft's mode).
    """

    def __init__(self, capacity: int = 0) -> None:
        """A fleet with room for `capacity` aircraft."""

    def add(self, aircraft: Aircraft, cruise_fl: float | None = None, distance_nm: float | None = None, mass_kg: float | None = None, isa_dev_K: float | None = None, wind: float | Mapping[str, Any] | None = None, flight_plan: str | os.PathLike[str] | Mapping[str, Any] | None = None, weather: Weather | str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None, weather_time: str | float | None = None, tod_nm: float | None = None, dt: float = 1.0, model: str | None = None, reduced_power: bool = True, expedited_descent: bool = False, state: Mapping[str, float] | None = None, speeds: Mapping[str, Mapping[str, float]] | None = None, short_distance: str = 'adapt') -> int:
        """
        Add an aircraft at its departure field, on the climb schedule, or airborne (state: a dict of the observed
        state with the keys of Aircraft.predict_from_state: h_m, vcas_mps, rocd_mps, lat_deg, ...; the flight's
        arguments are then what remains of its intent, a flight plan joined at its next waypoint; short_distance as
        Aircraft.predict_from_state's, a UserWarning when it adapts; from the field over a distance as
        Aircraft.predict's: the aircraft then flies the lowered level, with a UserWarning); returns its id
        (ids of removed aircraft are reused). The flight's arguments are those of Aircraft.predict(). tod_nm:
        top-of-descent distance [NM] from where it enters (None: solved by a prediction with step dt [s], so that it
        lands at the destination; inf: never descends). Invalidates the views.
        """

    def remove(self, id: int) -> None:
        """
        Remove an aircraft (KeyError for an unknown id): the last aircraft takes its place. Invalidates the views.
        """

    def step(self, dt: float) -> None:
        """
        Advance every aircraft by dt [s] (> 0), as the C++ step() advances each one (landed aircraft stay). Releases the GIL.
        """

    def index(self, id: int) -> int:
        """
        The position of an aircraft in the state arrays (KeyError for an unknown id).
        """

    def state(self, id: int) -> dict[str, float]:
        """A copy of an aircraft's state as a dict (SI; phase and config as int)."""

    def performance(self) -> dict[str, NDArray[numpy.float64]]:
        """
        The speeds [m/s], Mach, ROCD [m/s], flight-path angle [rad], thrust and drag [N], fuel flow [kg/s], energy share
        factor and bank angle [deg] of every aircraft's current state (new arrays, in the order of `ids`).
        """

    @property
    def ids(self) -> Annotated[NDArray[numpy.uint32], dict(shape=(None,))]:
        """the aircraft ids in the order of the state arrays (a copy, uint32)"""

    @property
    def capacity(self) -> int:
        """aircraft the arrays hold without moving"""

    def reserve(self, n: int) -> None:
        """Make room for n aircraft (the arrays move: invalidates the views)."""

    @property
    def stats(self) -> dict[str, int]:
        """aircraft-steps taken by the vectorised kernel, by the scalar step and by the level flight's step"""

    def __len__(self) -> int: ...

    def __contains__(self, arg: int, /) -> bool: ...

    @property
    def t_s(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        time since take-off [s] (a view, valid until the next add() or remove())
        """

    @property
    def dist_m(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        along-track ground distance [m] (a view, valid until the next add() or remove())
        """

    @property
    def h_m(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """altitude [m] (a view, valid until the next add() or remove())"""

    @property
    def vtas(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """true airspeed [m/s] (a view, valid until the next add() or remove())"""

    @property
    def mass_kg(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """mass [kg] (a view, valid until the next add() or remove())"""

    @property
    def fuel_kg(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """fuel used [kg] (a view, valid until the next add() or remove())"""

    @property
    def cruise_h_m(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        altitude held in cruise [m] (a view, valid until the next add() or remove())
        """

    @property
    def tod_m(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        top-of-descent distance [m] (a view, valid until the next add() or remove())
        """

    @property
    def lat_deg(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        latitude [deg] on a route (NaN without one) (a view, valid until the next add() or remove())
        """

    @property
    def lon_deg(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        longitude [deg] on a route (NaN without one) (a view, valid until the next add() or remove())
        """

    @property
    def track_deg(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        true track [deg] on a route (NaN without one) (a view, valid until the next add() or remove())
        """

    @property
    def heading_deg(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,))]:
        """
        true heading [deg] on a route (NaN without one) (a view, valid until the next add() or remove())
        """

    @property
    def phase(self) -> Annotated[NDArray[numpy.int32], dict(shape=(None,))]:
        """
        phase: climb 0, cruise 1, descent 2, landed 3 (a view, valid until the next add() or remove())
        """

    @property
    def config(self) -> Annotated[NDArray[numpy.int32], dict(shape=(None,))]:
        """
        configuration: TO 0, IC 1, CR 2, AP 3, LD 4 (a view, valid until the next add() or remove())
        """

    @property
    def flags(self) -> Annotated[NDArray[numpy.uint32], dict(shape=(None,))]:
        """
        sticky SampleFlag bits (a view, valid until the next add() or remove())
        """

def _predict_batch(aircraft: Sequence[Aircraft], plans: Sequence[tuple[str, str]], columns: Mapping[str, NDArray[Any]], dt: float = 1.0, model: str = 'bada37', reduced_power: bool = True, expedited_descent: bool = False, samples: bool = False) -> dict[str, Any]:
    """
    Predict many whole flights in one call (badatp.ensemble's chunks; not a public API): a dict of result arrays, 'error' and 'note' lists and, with samples=True, the concatenated samples.
    """
