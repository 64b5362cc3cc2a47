"""metadata.txt is the single source of the version and the supported QGIS range."""

import configparser
import re
import subprocess
from urllib.parse import urlparse

from helpers import REPO
from uavcoverage.plugin.metadata import plugin_version, read_metadata

REPOSITORY_FIELDS = ("name", "qgisMinimumVersion", "description", "about", "version", "author", "email",
                     "repository", "tracker", "homepage", "tags", "category", "icon")
"""What the QGIS plugin repository reads from metadata.txt: its validator requires name, description,
version, qgisMinimumVersion, author, email, about, tracker and repository, and reads homepage, tags and
icon; category is where the plugin manager files the plugin. (It reads no license field: it requires a
LICENSE file in the zip.) The email is still a placeholder (uavcoverage@example.org)."""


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


def _repository_view() -> dict[str, str]:
    """metadata.txt read as the plugin repository's validator reads it: keys case-sensitive."""
    parser = configparser.ConfigParser(interpolation=None)
    parser.optionxform = str
    parser.read_string((REPO / "metadata.txt").read_text(encoding="utf-8"))
    return dict(parser["general"])


def test_metadata_has_every_field_the_plugin_repository_reads():
    meta = _repository_view()
    missing = [field for field in REPOSITORY_FIELDS if not meta.get(field, "").strip()]
    assert not missing, f"metadata.txt lacks {missing}"
    for field in ("repository", "tracker", "homepage"):      # the validator refuses anything else
        url = urlparse(meta[field])
        assert url.scheme == "https" and url.netloc, (field, meta[field])
    assert "/" not in meta["author"]                         # "Author name cannot contain slashes."
    assert re.fullmatch(r"[^@\s]+@[^@\s]+\.[a-z]+", meta["email"])
    assert re.fullmatch(r"\d+\.\d+(\.\d+)?", meta["version"])


def test_the_icon_and_the_license_exist_and_ship_in_the_zip():
    """The repository shows the icon metadata.txt names and refuses a zip without LICENSE."""
    icon = _repository_view()["icon"]
    assert (REPO / icon).is_file(), icon
    license_text = (REPO / "LICENSE").read_text(encoding="utf-8")
    assert "GNU GENERAL PUBLIC LICENSE" in license_text and "Version 2, June 1991" in license_text
    attributes = subprocess.run(["git", "check-attr", "export-ignore", "--", "LICENSE", "metadata.txt", icon,
                                 *(str(parent) for parent in (REPO / icon).relative_to(REPO).parents
                                   if str(parent) != ".")],
                                cwd=REPO, capture_output=True, text=True, check=True).stdout
    assert attributes.count("export-ignore: unspecified") == len(attributes.splitlines()), attributes
