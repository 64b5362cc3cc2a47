"""What the qgis_process tests share: the plugin as users install it (the zip ``make package`` builds),
unpacked into a throwaway QGIS profile, and qgis_process run in that profile.

``/usr/bin/qgis_process`` fails on Debian 12 (its wrapper passes --noversioncheck), so the tests call
``qgis_process.bin``. The profile lives in a temporary folder (QGIS_CUSTOM_CONFIG_PATH); plugins are
unpacked into the profile's own plugins folder, where the plugin manager's "Install from ZIP" puts
them, and enabled with ``plugins enable``.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
GEOS_PROBE = Path(__file__).resolve().parent / "geosprobe"
"""A test-only plugin (never shipped): ``geosprobe:ring`` reports how shapely reads a ring in qgis_process."""
SAMPLE = REPO / "resources" / "sample" / "field.gpkg"
QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"
PLUGIN = "uavcoverage"
PAPER_CAMERA = ["--SENSOR_WIDTH=6.17", "--FOCAL_LENGTH=5.0", "--ALTITUDE=120", "--SIDE_OVERLAP=30"]
"""§5's camera and flight as qgis_process arguments: 6.17 mm sensor, f = 5.0 mm, 120 m, 30 % side overlap."""


def build_plugin_zip(target: Path) -> Path:
    """The installable zip, built by scripts/package.py as ``make package`` builds it: the committed tree
    (``git archive HEAD``) plus the compiled translations of i18n/. These tests test the committed tree,
    so ``--allow-dirty``: during development uncommitted changes are left out (package.py lists them on
    its stderr), and a clean CI clone has none."""
    command = [sys.executable, str(REPO / "scripts" / "package.py"), "--allow-dirty", str(target)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"scripts/package.py {target} failed ({done.returncode}):\n{done.stdout}\n"
                           f"{done.stderr}")
    return target


def plugins_folder(profile: Path) -> Path:
    """Where QGIS looks for the plugins of the default user profile under ``profile``."""
    return profile / "profiles" / "default" / "python" / "plugins"


class QgisProcess:
    """qgis_process.bin in its own profile, with ``python_path`` (or no PYTHONPATH at all) for its Python."""

    def __init__(self, profile: Path, python_path: str | None):
        self.profile = profile
        self.env = dict(os.environ, QT_QPA_PLATFORM="offscreen", QGIS_CUSTOM_CONFIG_PATH=str(profile))
        runtime = profile / "xdg"
        runtime.mkdir(mode=0o700, parents=True, exist_ok=True)
        self.env["XDG_RUNTIME_DIR"] = str(runtime)
        self.env.pop("PYTHONPATH", None)
        self.env.pop("QGIS_PLUGINPATH", None)       # plugins come from the profile only
        if python_path:
            self.env["PYTHONPATH"] = python_path

    @property
    def plugins(self) -> Path:
        return plugins_folder(self.profile)

    def run(self, *args, timeout=300, check=True) -> subprocess.CompletedProcess:
        done = subprocess.run([QGIS_PROCESS, *args], env=self.env, capture_output=True, text=True,
                              timeout=timeout, check=False)
        if check and done.returncode != 0:
            raise AssertionError(f"qgis_process {' '.join(args)} failed ({done.returncode}):\n{done.stdout}\n"
                                 f"{done.stderr}")
        return done

    def run_json(self, *args, **kwargs) -> dict:
        return json.loads(self.run("--json", *args, **kwargs).stdout)


def installed(profile: Path, plugin_zip: Path, python_path: str | None,
              with_probe: bool = False) -> QgisProcess:
    """A new profile with ``plugin_zip`` unpacked into its plugins folder (and the GEOS probe beside it
    when ``with_probe``), every plugin enabled: qgis_process as a user who installed the zip."""
    tool = QgisProcess(profile, python_path)
    tool.plugins.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(plugin_zip) as archive:
        archive.extractall(tool.plugins)
    tool.run("plugins", "enable", PLUGIN)
    if with_probe:
        shutil.copytree(GEOS_PROBE, tool.plugins / GEOS_PROBE.name)
        tool.run("plugins", "enable", GEOS_PROBE.name)
    return tool


def venv_site_packages() -> str:
    """The venv's packages (shapely, pulp, highspy …) for qgis_process's Python; "" outside a venv."""
    return sysconfig.get_paths()["purelib"] if sys.prefix != sys.base_prefix else ""
