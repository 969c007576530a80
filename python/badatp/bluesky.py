"""badatp as a BlueSky performance model (bluesky-simulator 1.1.1).

Importing this module registers the performance model ``BADATP`` with BlueSky; select it with the
stack command ``PERF BADATP`` (or :func:`enable`, which does both)::

    import bluesky as bs
    bs.init(mode="sim", detached=True)
    import badatp.bluesky; badatp.bluesky.enable()        # = import + stack("PERF BADATP")
    bs.stack.stack("CRE KL1 A320 52 4 90 FL100 250")

or as a BlueSky plugin: copy (or symlink) ``badatp/badatp_perf.py`` into BlueSky's plugin directory
and ``PLUGIN LOAD BADATP_PERF`` (add ``'badatp_perf'`` to ``enabled_plugins`` in the settings file to
load it at start-up).

The BADA directory: the setting ``badatp_data_dir`` (``bs.settings.badatp_data_dir = "/path/BADA3"``
or in BlueSky's settings.cfg), else the environment variable ``BADATP_BLUESKY_DIR``, else the
manual's A306 example carried by the package. ICAO codes resolve through the directory's
SYNONYM.NEW/.LST (``A320`` → ``J2M___`` in EUROCONTROL's demo dataset). A type the directory does not
know flies the model of the setting ``badatp_fallback_type`` (default: the first code of the
directory), with a warning on the console.

ΔT_ISA: the setting ``badatp_isa_dev_K`` [K] (default 0), read at every update; the atmosphere of
the performance is BADA's (3.2) at that ΔT (BlueSky's own kinematics stay ISA).

Every update (every ``performance_dt`` simulated seconds) the mass of each aircraft is reduced by the
fuel burnt since the previous update (fuel flow × dt), then ONE call into the C++ core evaluates all
aircraft of all types at their actual altitude, TAS, vertical speed and mass (see
:func:`evaluate`). The arrays of ``bs.traf.perf`` (SI):

    thrust [N], drag [N], fuelflow [kg/s], mass [kg], phase (0 climb, 1 level, 2 descent:
    badatp.PHASES), config (0 TO, 1 IC, 2 CR, 3 AP, 4 LD: badatp.CONFIGURATIONS),
    vmin, vmax [m/s CAS], vsmin, vsmax [m/s], hmax [m], axmax [m/s^2], esf [-], model (index into
    perf.models), Sref [m^2], engtype (0 jet, 1 turboprop, 2 piston).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

import bluesky as bs
from bluesky import settings
from bluesky.core import timed_function
from bluesky.traffic.performance.perfbase import PerfBase

from . import DATA_DIR, Database, cas_to_tas, tas_to_cas
from ._badatp import _state_performance

settings.set_variable_defaults(performance_dt=1.0, badatp_data_dir="", badatp_isa_dev_K=0.0,
                               badatp_fallback_type="", badatp_level_vs_mps=0.5)

#: Vertical speed [m/s] within ±which an aircraft counts as level (setting badatp_level_vs_mps).
LEVEL_VS_MPS = 0.5

_ENGINES = {"jet": 0, "turboprop": 1, "piston": 2}


def data_dir() -> Path:
    """The BADA directory used: setting badatp_data_dir, env BADATP_BLUESKY_DIR, or the package's A306 data."""
    d = getattr(settings, "badatp_data_dir", "") or os.environ.get("BADATP_BLUESKY_DIR", "")
    return Path(d) if d else DATA_DIR


def isa_dev_K() -> float:
    """ΔT_ISA [K] of the performance (setting badatp_isa_dev_K, default 0)."""
    return float(getattr(settings, "badatp_isa_dev_K", 0.0))


def evaluate(models, model, h_m, vtas_mps, vs_mps, mass_kg, isa_dev_K=0.0, h_field_m=0.0, mach_hold=None,
             level_vs_mps=LEVEL_VS_MPS):
    """What the model puts into BlueSky, for arrays of states: one call into the C++ core.

    models: a list of badatp.Aircraft; model: int index into models per aircraft; h_m [m], vtas_mps
    [m/s TAS], vs_mps [m/s], mass_kg [kg] (> 0), h_field_m [m] (the field of the configuration
    thresholds; BlueSky: 0, heights above sea level), isa_dev_K [K], mach_hold (flags: constant Mach
    in the energy share factor; None: at or above the tropopause). Returns a dict of arrays: phase,
    config (int8), thrust_N, drag_N, fuel_kgps, vcas_mps, mach, esf, vmin_cas_mps, vmax_cas_mps,
    vsmin_mps, vsmax_mps, hmax_m, axmax_mps2.

    Climb (vs > level_vs_mps): max climb thrust with reduced power, clean drag, nominal fuel flow
    (3.7.1, 3.8, 3.9); level: thrust = drag of the configuration's polar capped at the max cruise
    thrust, cruise fuel flow (3.7.2); descent (vs < -level_vs_mps): descent thrust and fuel flow of
    the configuration (3.7.3, 3.9). Configuration by height and CAS (3.5 (b), 5.6, 5.7): climb rule
    climbing, descent rule level and descending. vmin = C_Vmin V_stall of the configuration, vmax =
    min(VMO, MMO) as CAS, hmax = h_max/act at the mass and ΔT, vsmax/vsmin = ROCD (total-energy
    model, 3.1) at max climb thrust / descent thrust, axmax = the longitudinal limit of 5.2.
    """
    return _state_performance(list(models), np.ascontiguousarray(model, dtype=np.int32), h_m, vtas_mps, vs_mps,
                              mass_kg, float(isa_dev_K), h_field_m, mach_hold, float(level_vs_mps))


class BADATP(PerfBase):
    """BADA 3 performance from badatp's C++ core for every aircraft of any mix of types (PERF BADATP)."""

    def __init__(self):
        super().__init__()
        self.models = []        # badatp.Aircraft, indexed by perf.model
        self._index = {}        # BlueSky type -> index in models
        self._db = None
        self._db_dir = None
        self._mref = np.array([])  # reference mass per model [kg]
        with self.settrafarrays():
            self.model = np.array([], dtype=np.int32)  # index into self.models
            self.config = np.array([], dtype=np.int8)  # TO 0, IC 1, CR 2, AP 3, LD 4
            self.esf = np.array([])                    # energy share factor [-]
            self.fuelburnt = np.array([])              # fuel burnt since creation [kg]

    # --- types -----------------------------------------------------------------------------------
    def _database(self):
        d = data_dir()
        if self._db is None or d != self._db_dir:
            self._db, self._db_dir = Database(d), d
            self.models, self._index = [], {}
        return self._db

    def _model_index(self, actype):
        key = actype.upper()
        i = self._index.get(key)
        if i is not None:
            return i
        db = self._database()
        code = key
        if key not in db:
            code = getattr(settings, "badatp_fallback_type", "") or db.codes()[0]
            print(f"badatp.bluesky: type {actype} not in {self._db_dir}, flown as {code}", file=sys.stderr)
        ac = db.load(code)
        for j, m in enumerate(self.models):  # synonyms of one model share it
            if m.stem == ac.stem:
                self._index[key] = j
                return j
        self.models.append(ac)
        self._mref = np.append(self._mref, ac.opf.m_ref_t * 1000.0)
        self._index[key] = len(self.models) - 1
        return len(self.models) - 1

    # --- BlueSky's interface ---------------------------------------------------------------------
    def create(self, n=1):
        super().create(n)
        types = bs.traf.type[-n:]
        idx = np.empty(n, dtype=np.int32)
        for t in set(types):  # one look-up per distinct type
            idx[[j for j, x in enumerate(types) if x == t]] = self._model_index(t)
        self.model[-n:] = idx
        self.mass[-n:] = self._mref[idx]  # BADA's reference mass
        self.fuelburnt[-n:] = 0.0
        self.Sref[-n:] = [self.models[i].opf.s_m2 for i in idx]
        self.engtype[-n:] = [_ENGINES.get(self.models[i].opf.engine, 0) for i in idx]
        self._evaluate(slice(-n, None))

    def _evaluate(self, sl=slice(None)):
        r = evaluate(self.models, self.model[sl], bs.traf.alt[sl], bs.traf.tas[sl], bs.traf.vs[sl], self.mass[sl],
                     isa_dev_K(), 0.0, None, float(getattr(settings, "badatp_level_vs_mps", LEVEL_VS_MPS)))
        self.phase[sl] = r["phase"]
        self.config[sl] = r["config"]
        self.thrust[sl] = r["thrust_N"]
        self.drag[sl] = r["drag_N"]
        self.fuelflow[sl] = r["fuel_kgps"]
        self.esf[sl] = r["esf"]
        self.vmin[sl] = r["vmin_cas_mps"]
        self.vmax[sl] = r["vmax_cas_mps"]
        self.vsmin[sl] = r["vsmin_mps"]
        self.vsmax[sl] = r["vsmax_mps"]
        self.hmax[sl] = r["hmax_m"]
        self.axmax[sl] = r["axmax_mps2"]
        return r

    @timed_function(name="performance", dt=settings.performance_dt, hook="preupdate")
    def update(self, dt=settings.performance_dt):
        """Burn the fuel of the last dt [s] at the fuel flow of the previous update, then evaluate all aircraft."""
        if len(self.mass) == 0:
            return
        burnt = self.fuelflow * dt
        self.mass -= burnt
        self.fuelburnt += burnt
        self._evaluate()

    def limits(self, intent_v, intent_vs, intent_h, ax):
        """Allowed TAS [m/s], vertical speed [m/s] and altitude [m]: the intent within the envelope."""
        if len(self.mass) == 0:
            return intent_v, intent_vs, intent_h
        allow_h = np.minimum(intent_h, self.hmax)
        dT = isa_dev_K()
        h = bs.traf.alt
        v_cas = tas_to_cas(intent_v, h, dT)
        lim_cas = np.clip(v_cas, self.vmin, np.maximum(self.vmin, self.vmax))
        allow_v = np.where(lim_cas != v_cas, cas_to_tas(lim_cas, h, dT), intent_v)
        allow_vs = np.clip(intent_vs, np.minimum(self.vsmin, 0.0), np.maximum(self.vsmax, 0.0))
        return allow_v, allow_vs, allow_h

    def currentlimits(self, id=None):
        """Min TAS, max TAS [m/s], min and max vertical speed [m/s] of all aircraft (or aircraft id)."""
        dT = isa_dev_K()
        vtmin = cas_to_tas(self.vmin, bs.traf.alt, dT)
        vtmax = cas_to_tas(self.vmax, bs.traf.alt, dT)
        if id is not None:
            return vtmin[id], vtmax[id], self.vsmin[id], self.vsmax[id]
        return vtmin, vtmax, self.vsmin, self.vsmax

    def show_performance(self, acid: "acid"):
        """Show the badatp performance of aircraft 'acid'."""
        m = self.models[self.model[acid]]
        return True, (f"badatp model {m.stem} ({self._db_dir})\n"
                      f"Phase: {('climb', 'level', 'descent')[int(self.phase[acid])]}, "
                      f"configuration {('TO', 'IC', 'CR', 'AP', 'LD')[int(self.config[acid])]}\n"
                      f"Thrust: {self.thrust[acid] / 1000:.1f} kN, drag: {self.drag[acid] / 1000:.1f} kN\n"
                      f"Fuel flow: {self.fuelflow[acid]:.3f} kg/s, mass {self.mass[acid]:.0f} kg\n"
                      f"Speed envelope: {self.vmin[acid] / 0.514444:.0f} - {self.vmax[acid] / 0.514444:.0f} kt CAS\n"
                      f"Ceiling: {self.hmax[acid] / 0.3048:.0f} ft")


def enable(data_dir: str | os.PathLike | None = None, isa_dev_K: float | None = None) -> None:
    """Select BADATP as BlueSky's performance model (the stack command PERF BADATP), optionally
    setting the BADA directory (setting badatp_data_dir) and ΔT_ISA [K] (setting badatp_isa_dev_K)
    first. Call after bluesky.init(); aircraft created before keep the previous model's arrays."""
    if data_dir is not None:
        settings.badatp_data_dir = str(data_dir)
    if isa_dev_K is not None:
        settings.badatp_isa_dev_K = float(isa_dev_K)
    BADATP.select()
