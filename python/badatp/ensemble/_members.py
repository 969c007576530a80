"""The members of an ensemble: the spreads of the perturbed inputs and each member's random draws,
derived from (seed, flight id, member) alone."""

from __future__ import annotations

import hashlib
from dataclasses import asdict, dataclass

import numpy as np

__all__ = ["Spread", "member_normals", "perturbations"]

#: Bumped when the derivation of the draws changes (it is part of every member's seed).
STREAM_VERSION = 1
#: Standard normal draws per member, in this order: mass, ΔT, wind u, wind v, wind turn, CAS, Mach.
DRAWS = 7


@dataclass(frozen=True)
class Spread:
    """Standard deviations of the members' perturbations (normal, mean 0). Defaults are illustrative
    magnitudes of the uncertainty of a prediction made before departure, not a calibration."""

    mass_sd_pct: float = 5.0
    """take-off mass, % of the flight's base mass (ignored when mass_sd_kg is set); clipped to [m_min, m_max]"""
    mass_sd_kg: float | None = None
    """take-off mass [kg], the same for every type (instead of mass_sd_pct)"""
    isa_dev_sd_K: float = 2.0
    """temperature deviation from ISA [K], added to the flight's"""
    wind_sd_kt: float = 10.0
    """each component of a wind error vector [kt] (east and north on a flight plan; along track over a distance)"""
    wind_dir_sd_deg: float = 0.0
    """turn of the flight plan's wind [deg] (before the error vector; no effect over a distance)"""
    cas_sd_kt: float = 5.0
    """offset of the schedule's CAS V1 and V2 [kt], all phases"""
    mach_sd: float = 0.01
    """offset of the schedule's Mach [-], all phases"""

    def __post_init__(self) -> None:
        for k, v in asdict(self).items():
            if v is None:
                continue
            if not (isinstance(v, (int, float)) and np.isfinite(v) and v >= 0):
                raise ValueError(f"spread {k} must be a finite number >= 0, got {v!r}")

    @classmethod
    def none(cls) -> Spread:
        """No spread: every member is the deterministic prediction."""
        return cls(0.0, None, 0.0, 0.0, 0.0, 0.0, 0.0)

    def as_dict(self) -> dict:
        return asdict(self)


def _key_words(key: str) -> int:
    """The flight id as a 128-bit integer (BLAKE2b of its UTF-8 text)."""
    return int.from_bytes(hashlib.blake2b(key.encode("utf-8"), digest_size=16).digest(), "little")


def member_normals(seed: int, key: str, members: int) -> np.ndarray:
    """The standard normal draws of the members 0 ... members-1 of one flight, shape (members, DRAWS):
    member m's row comes from its own generator seeded by (STREAM_VERSION, seed, BLAKE2b(id), m), so it
    depends on nothing else (not the number of members, chunks or workers)."""
    k = _key_words(key)
    z = np.empty((members, DRAWS))
    for m in range(members):
        g = np.random.Generator(np.random.PCG64(np.random.SeedSequence([STREAM_VERSION, seed, k, m])))
        z[m] = g.standard_normal(DRAWS)
    return z


def perturbations(spread: Spread, z: np.ndarray) -> dict[str, np.ndarray]:
    """The members' perturbations (the d_* columns of the C++ batch) from their draws z (n, DRAWS).
    A zero spread gives exact zeros (the deterministic prediction)."""

    def scaled(sd: float, j: int) -> np.ndarray:
        return np.zeros(len(z)) if sd == 0 else sd * z[:, j]

    return {
        "d_mass_kg": scaled(spread.mass_sd_kg or 0.0, 0) if spread.mass_sd_kg is not None else np.zeros(len(z)),
        "d_mass_rel": scaled(spread.mass_sd_pct / 100.0, 0) if spread.mass_sd_kg is None else np.zeros(len(z)),
        "d_isa_K": scaled(spread.isa_dev_sd_K, 1),
        "d_wind_u_kt": scaled(spread.wind_sd_kt, 2),
        "d_wind_v_kt": scaled(spread.wind_sd_kt, 3),
        "d_wind_rot_deg": scaled(spread.wind_dir_sd_deg, 4),
        "d_cas_kt": scaled(spread.cas_sd_kt, 5),
        "d_mach": scaled(spread.mach_sd, 6),
    }
