"""The optional dependencies of badatp's modules (the extras of pyproject.toml) and the message a
missing one gives: which module is missing and which extra installs it."""

from __future__ import annotations

import importlib
from types import ModuleType

#: The extras and the modules each brings: `pip install badatp[<extra>]`.
EXTRAS: dict[str, tuple[str, ...]] = {
    "pandas": ("pandas",),
    "ensemble": ("pandas", "pyarrow", "tqdm", "distributed"),
    "traffic": ("pandas", "traffic"),
}


class MissingExtra(ImportError):
    """An optional dependency is not installed: says which, and the extra that installs it."""


def missing(extra: str, modules: tuple[str, ...] | None = None) -> list[str]:
    """The modules of an extra (or the given ones) that cannot be imported."""
    out = []
    for name in modules if modules is not None else EXTRAS[extra]:
        try:
            importlib.import_module(name)
        except ImportError:
            out.append(name)
    return out


def require(what: str, extra: str, modules: tuple[str, ...] | None = None) -> None:
    """MissingExtra naming `what` (a module or a command), the missing modules and the extra that has them."""
    gone = missing(extra, modules)
    if gone:
        raise MissingExtra(f"{what} needs {', '.join(gone)}, of badatp's extra [{extra}]: pip install 'badatp[{extra}]'")


def module(name: str, what: str, extra: str) -> ModuleType:
    """Import an optional module, or MissingExtra for `what` with the extra that installs it."""
    require(what, extra, (name,))
    return importlib.import_module(name)
