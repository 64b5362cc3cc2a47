"""Which third-party Python packages the algorithms need, and how to tell the user what is missing.

Pure Python, no QGIS: the provider imports this to decide, per algorithm, whether it can run
(``canExecute``), so a missing package never breaks QGIS, it only greys out what needs it.
"""
from __future__ import annotations

import os
import re
import sys
from dataclasses import dataclass
from importlib import import_module

from .core.i18n import tr

UNKNOWN_VERSION = "0+unknown"
"""What a package built without its version (Debian sid's python3-shapely 2.2) reports, in its
``__version__`` and in its installed metadata alike."""


@dataclass(frozen=True)
class Requirement:
    module: str
    pip_spec: str
    min_major: int = 0
    since_min_major: str = ""
    """A module attribute that first came with ``min_major``: it tells a release that reports no version."""

    def problem(self) -> str | None:
        """None when importable (and new enough), else the reason in words."""
        try:
            mod = import_module(self.module)
        except Exception as exc:  # ImportError, or a broken install raising anything
            return tr("{module} is not installed ({reason})").format(module=self.module, reason=str(exc))
        version = str(getattr(mod, "__version__", UNKNOWN_VERSION))
        if version == UNKNOWN_VERSION and self.since_min_major and hasattr(mod, self.since_min_major):
            return None
        major = int(version.split(".")[0]) if version.split(".")[0].isdigit() else 0
        if major < self.min_major:
            return tr("{module} {version} is too old; {spec} is needed").format(
                module=self.module, version=version, spec=self.pip_spec)
        return None


OLDEST_GEOS = (3, 10)
"""The oldest GEOS the core runs on (Ubuntu 22.04's); core code calls no shapely function that needs a
newer one."""

# The GEOS that each series of shapely's PyPI wheels bundles, read off the wheels themselves
# (2.0.7 → 3.11.4, 2.1.2 → 3.13.1, 2.2.0 → 3.14.1). No wheel bundles GEOS 3.10 or 3.12.
WHEEL_SERIES_FOR_GEOS = {
    (3, 11): "shapely>=2.0,<2.1",
    (3, 13): "shapely>=2.1,<2.2",
    (3, 14): "shapely>=2.2,<2.3",
}


def geos_series(version: str) -> tuple[int, int] | None:
    """(major, minor) of a GEOS version text such as ``3.11.1-CAPI-1.17.1``; None if it has none."""
    match = re.match(r"\s*(\d+)\.(\d+)", version)
    return (int(match.group(1)), int(match.group(2))) if match else None


GEOMETRY = (Requirement("shapely", "shapely>=2", min_major=2, since_min_major="get_coordinates"),
            Requirement("pyproj", "pyproj"))
SOLVERS = (Requirement("pulp", "pulp>=2.8,<5"),)


def missing(requirements) -> list[tuple[Requirement, str]]:
    return [(req, why) for req in requirements if (why := req.problem()) is not None]


def missing_message(requirements, qgis_geos_version: str = "") -> str | None:
    """A plain-words message naming each missing package and how to install it, or None.

    With QGIS's GEOS version, shapely's install command names the wheels built on that GEOS series.
    """
    gaps = missing(requirements)
    if not gaps:
        return None
    matching_shapely = WHEEL_SERIES_FOR_GEOS.get(geos_series(qgis_geos_version))
    specs = [matching_shapely if req.module == "shapely" and matching_shapely else req.pip_spec
             for req, _ in gaps]
    if _numpy_major() == 1:
        specs.append("numpy<2")  # keep pip from upgrading the numpy the system GDAL is built against
    specs_text = " ".join(f'"{spec}"' for spec in specs)
    reasons = "; ".join(why for _, why in gaps)
    return tr(
        "This algorithm needs Python packages that QGIS cannot import: {reasons}. "
        "Install them with the qpip plugin (Plugins > Manage and Install Plugins > qpip, then restart QGIS), "
        "or in a terminal with the Python that runs QGIS: python3 -m pip install --user {specs}"
    ).format(reasons=reasons, specs=specs_text)


def _numpy_major() -> int | None:
    """The major version of the numpy QGIS's Python has, or None without numpy."""
    try:
        return int(str(import_module("numpy").__version__).split(".")[0])
    except (ImportError, ValueError):
        return None


def shapely_fix(qgis_geos: tuple[int, int], platform: str = sys.platform) -> str:
    """The command (in words) that gives shapely the GEOS series QGIS runs on, for ``platform``."""
    if platform.startswith("win"):
        return tr("install shapely from the OSGeo4W installer (package python3-shapely) and remove the "
                  "shapely that pip or qpip installed")
    if platform == "darwin":
        return tr("remove the shapely that pip or qpip installed, so that QGIS uses the one its installer "
                  "ships")
    series = WHEEL_SERIES_FOR_GEOS.get(qgis_geos)
    if series:
        return tr("install your distribution's shapely 2 where it has one (Debian 13 and later, Ubuntu "
                  "24.04 and later: apt install python3-shapely), or the wheels that bundle GEOS {geos}: "
                  "python3 -m pip install --user \"{spec}\"").format(
            geos="{}.{}".format(*qgis_geos), spec=series)
    return tr("install your distribution's shapely 2 where it has one (Debian 13 and later, Ubuntu 24.04 "
              "and later: apt install python3-shapely), or build shapely on the system GEOS: "
              "python3 -m pip install --user --no-binary shapely "
              "\"shapely>=2,<3\" (needs the GEOS development files, e.g. libgeos-dev)")


def geos_mismatch_message(qgis_geos_version: str, platform: str = sys.platform) -> str | None:
    """None when shapely runs on the GEOS series QGIS runs on, else why not and what fixes it.

    QGIS loads its GEOS into the process's global symbol scope (``qgis_process`` and the desktop
    application do), so a shapely that bundles another GEOS series binds most GEOS functions to QGIS's
    library and the newest ones to its own copy, which then misreads the other's geometries: wrong
    coordinates in silence, or a GEOSException later. Same major.minor means the same C API.
    """
    try:
        shapely = import_module("shapely")
    except Exception:  # the missing-package check reports it
        return None
    qgis_geos = geos_series(qgis_geos_version)
    ours = tuple(getattr(shapely, "geos_version", ())[:2])
    if qgis_geos is None or ours == qgis_geos:
        return None
    return tr(
        "shapely {shapely_version} ({location}) is built on GEOS {shapely_geos}, but QGIS runs on GEOS "
        "{qgis_geos}; two GEOS in one process corrupt geometries. To fix it, {fix}, then restart QGIS."
    ).format(shapely_version=getattr(shapely, "__version__", "?"),
             location=os.path.dirname(getattr(shapely, "__file__", "") or "?"),
             shapely_geos=".".join(str(part) for part in ours), qgis_geos="{}.{}".format(*qgis_geos),
             fix=shapely_fix(qgis_geos, platform))


def refusal_message(requirements, qgis_geos_version: str) -> str | None:
    """Why the algorithms cannot run here (a missing package, or two GEOS in the process), or None."""
    return missing_message(requirements, qgis_geos_version) or geos_mismatch_message(qgis_geos_version)
