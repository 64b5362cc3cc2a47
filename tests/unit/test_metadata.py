"""metadata.txt is the single source of the version and the supported QGIS range."""

from uavcoverage.plugin.metadata import plugin_version, read_metadata


def test_metadata_declares_what_qgis_and_the_plugin_repository_need():
    meta = read_metadata()
    assert (meta["qgisminimumversion"], meta["qgismaximumversion"]) == ("3.22", "4.99")
    assert meta["hasprocessingprovider"] == "yes" and meta["supportsqt6"] == "True"
    assert all(package in meta["about"] for package in ("shapely", "pyproj", "pulp", "highspy", "qpip"))


def test_version_is_read_from_the_file(tmp_path):
    path = tmp_path / "metadata.txt"
    path.write_text("[general]\nname=x\nversion=9.8.7\n", encoding="utf-8")
    assert read_metadata(str(path))["version"] == "9.8.7"
    assert plugin_version() == read_metadata()["version"]
