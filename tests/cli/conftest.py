"""qgis_process end to end, on what users install: the zip ``make package`` builds, unpacked into a
throwaway profile, with the venv's packages (cli_helpers.py)."""
from __future__ import annotations

from pathlib import Path

import pytest
from cli_helpers import SAMPLE, QgisProcess, build_plugin_zip, installed, venv_site_packages


@pytest.fixture(scope="session")
def plugin_zip(tmp_path_factory) -> Path:
    """scripts/package.py's zip, built once per session: every CLI test installs this one."""
    return build_plugin_zip(tmp_path_factory.mktemp("package") / "uavcoverage.zip")


@pytest.fixture(scope="session")
def qgis_process(tmp_path_factory, plugin_zip) -> QgisProcess:
    """A profile holding the zip's plugin and the test-only GEOS probe, both enabled."""
    return installed(tmp_path_factory.mktemp("cli") / "profile", plugin_zip, venv_site_packages(),
                     with_probe=True)


@pytest.fixture()
def sample_field() -> str:
    return f"{SAMPLE}|layername=field"
