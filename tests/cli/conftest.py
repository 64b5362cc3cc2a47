"""qgis_process end to end: a throwaway profile, the plugin staged as a copy, the venv's packages.

``/usr/bin/qgis_process`` fails on Debian 12 (its wrapper passes --noversioncheck), so the tests
call ``qgis_process.bin``. The profile lives in a temporary folder (QGIS_CUSTOM_CONFIG_PATH) and
the plugin is found through QGIS_PLUGINPATH, then enabled with ``plugins enable``.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
GEOS_PROBE = Path(__file__).resolve().parent / "geosprobe"
SAMPLE = REPO / "resources" / "sample" / "field.gpkg"
QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"
NOT_SHIPPED = {".git", ".venv", ".build", "tests", "bench", "scripts", ".ci", "dist", "demo-output",
               ".pytest_cache", ".hypothesis", ".qgis-settings", ".ruff_cache", "__pycache__"}


def stage_copy(target: Path) -> Path:
    """Copy the plugin as it would be installed: target/uavcoverage/…"""
    package = target / "uavcoverage"
    shutil.copytree(REPO, package, ignore=lambda folder, names: [n for n in names if n in NOT_SHIPPED])
    return package


class QgisProcess:
    def __init__(self, profile: Path, plugin_path: Path | None, python_path: str | None):
        self.env = dict(os.environ, QT_QPA_PLATFORM="offscreen", QGIS_CUSTOM_CONFIG_PATH=str(profile))
        runtime = profile / "xdg"
        runtime.mkdir(mode=0o700, parents=True, exist_ok=True)
        self.env["XDG_RUNTIME_DIR"] = str(runtime)
        self.env.pop("PYTHONPATH", None)
        if plugin_path is not None:
            self.env["QGIS_PLUGINPATH"] = str(plugin_path)
        if python_path:
            self.env["PYTHONPATH"] = python_path

    def run(self, *args, timeout=300, check=True) -> subprocess.CompletedProcess:
        done = subprocess.run([QGIS_PROCESS, *args], env=self.env, capture_output=True, text=True,
                              timeout=timeout, check=False)
        if check and done.returncode != 0:
            raise AssertionError(f"qgis_process {' '.join(args)} failed ({done.returncode}):\n{done.stdout}\n"
                                 f"{done.stderr}")
        return done

    def run_json(self, *args, **kwargs) -> dict:
        return json.loads(self.run("--json", *args, **kwargs).stdout)


def venv_site_packages() -> str:
    return sysconfig.get_paths()["purelib"] if sys.prefix != sys.base_prefix else ""


@pytest.fixture(scope="session")
def qgis_process(tmp_path_factory) -> QgisProcess:
    root = tmp_path_factory.mktemp("cli")
    plugins = root / "plugins"
    stage_copy(plugins)
    shutil.copytree(GEOS_PROBE, plugins / GEOS_PROBE.name)
    tool = QgisProcess(root / "profile", plugins, venv_site_packages())
    tool.run("plugins", "enable", "uavcoverage")
    tool.run("plugins", "enable", GEOS_PROBE.name)
    return tool


@pytest.fixture()
def sample_field() -> str:
    return f"{SAMPLE}|layername=field"
