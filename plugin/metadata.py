"""Read the plugin's ``metadata.txt`` (the single source of the version and QGIS range)."""

import configparser
import os

METADATA_PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "metadata.txt")


def read_metadata(path: str = METADATA_PATH) -> dict[str, str]:
    parser = configparser.ConfigParser(interpolation=None)
    with open(path, encoding="utf-8") as handle:
        parser.read_file(handle)
    return dict(parser["general"])


def plugin_version() -> str:
    return read_metadata()["version"]
