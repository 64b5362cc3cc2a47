"""Which third-party Python packages the algorithms need, and how to tell the user what is missing.

Pure Python, no QGIS: the provider imports this to decide, per algorithm, whether it can run
(``canExecute``), so a missing package never breaks QGIS, it only greys out what needs it.
"""
from __future__ import annotations

from dataclasses import dataclass
from importlib import import_module

from .core.text import tr


@dataclass(frozen=True)
class Requirement:
    module: str
    pip_spec: str
    min_major: int = 0

    def problem(self) -> str | None:
        """None when importable (and new enough), else the reason in words."""
        try:
            mod = import_module(self.module)
        except Exception as exc:  # noqa: BLE001 (ImportError, or a broken install raising anything)
            return tr("{module} is not installed ({reason})").format(module=self.module, reason=str(exc))
        version = str(getattr(mod, "__version__", "0"))
        major = int(version.split(".")[0]) if version.split(".")[0].isdigit() else 0
        if major < self.min_major:
            return tr("{module} {version} is too old; {spec} is needed").format(
                module=self.module, version=version, spec=self.pip_spec)
        return None


GEOMETRY = (Requirement("shapely", "shapely>=2", min_major=2), Requirement("pyproj", "pyproj"))
SOLVERS = (Requirement("pulp", "pulp>=2.8,<4"),)


def missing(requirements) -> list[tuple[Requirement, str]]:
    return [(req, why) for req in requirements if (why := req.problem()) is not None]


def missing_message(requirements) -> str | None:
    """A plain-words message naming each missing package and how to install it, or None."""
    gaps = missing(requirements)
    if not gaps:
        return None
    specs = " ".join(f'"{req.pip_spec}"' for req, _ in gaps)
    reasons = "; ".join(why for _, why in gaps)
    return tr(
        "This algorithm needs Python packages that QGIS cannot import: {reasons}. "
        "Install them with the qpip plugin (Plugins > Manage and Install Plugins > qpip, then restart QGIS), "
        "or in a terminal with the Python that runs QGIS: python3 -m pip install --user {specs} \"numpy<2\""
    ).format(reasons=reasons, specs=specs)
