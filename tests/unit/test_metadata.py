"""metadata.txt is the single source of the version and the supported QGIS range."""

import re

from helpers import REPO
from uavcoverage.plugin.metadata import plugin_version, read_metadata


def test_metadata_declares_what_qgis_and_the_plugin_repository_need():
    meta = read_metadata()
    assert (meta["qgisminimumversion"], meta["qgismaximumversion"]) == ("3.22", "4.99")
    assert meta["hasprocessingprovider"] == "yes" and meta["supportsqt6"] == "True"
    assert all(package in meta["about"] for package in ("shapely", "pyproj", "pulp", "highspy", "qpip"))


def test_version_is_read_from_the_file(tmp_path, monkeypatch):
    path = tmp_path / "metadata.txt"
    path.write_text("[general]\nname=x\nversion=9.8.7\n", encoding="utf-8")
    assert read_metadata(str(path))["version"] == "9.8.7"
    # plugin_version() is the version of the plugin's own metadata.txt (read off the file here, not through
    # read_metadata), even when the working folder holds another metadata.txt
    shipped = re.search(r"^version=(\S+)$", (REPO / "metadata.txt").read_text(encoding="utf-8"), re.M)
    monkeypatch.chdir(tmp_path)
    assert plugin_version() == shipped.group(1) != "9.8.7"
