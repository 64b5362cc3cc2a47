"""metadata.txt's changelog= is CHANGELOG.md's released versions, as scripts/changelog.py writes them."""

import configparser
import re

from helpers import REPO, load_script


def _script():
    return load_script("changelog")


def _as_qgis_reads(metadata: str) -> configparser.SectionProxy:
    """QGIS (qgis.utils, the plugin installer) reads metadata.txt with a default, interpolating parser."""
    parser = configparser.ConfigParser()
    parser.read_string(metadata)
    return parser["general"]


def test_metadata_changelog_is_what_the_script_writes():
    metadata = (REPO / "metadata.txt").read_text(encoding="utf-8")
    markdown = (REPO / "CHANGELOG.md").read_text(encoding="utf-8")
    assert _script().with_changelog(metadata, markdown) == metadata, "run `make changelog`"


def test_qgis_reads_every_released_version_and_item_back():
    markdown = (REPO / "CHANGELOG.md").read_text(encoding="utf-8")
    released = "## [" + markdown.split("\n## [Unreleased]", 1)[1].split("\n## [", 1)[1]  # versions on
    versions = re.findall(r"^## \[(\d[^\]]*)\] - (\S+)$", released, flags=re.MULTILINE)
    items = [line for line in released.splitlines() if line.startswith("- ")]
    shown = _as_qgis_reads((REPO / "metadata.txt").read_text(encoding="utf-8"))["changelog"].splitlines()
    headings = [line for line in shown if re.match(r"\d+\.\d+\.\d+ \(", line)]
    assert headings == [f"{version} ({date})" for version, date in versions] and versions
    assert len([line for line in shown if line.startswith("- ")]) == len(items) > 0
    assert not [line for line in shown if "Unreleased" in line or "issue 21" in line]


SMALL = """# Changelog

Intro text, not copied.

## [Unreleased]

### Added

- Not released yet.

## [1.1.0] - 2027-01-31

### Fixed

- A gap shown as 5 % instead of
  0.05 %.

## [1.0.0] - 2027-01-01

### Added

- First.

[1.1.0]: https://example.org/compare/v1.0.0...v1.1.0
"""

SMALL_ENTRY = """changelog=1.1.0 (2027-01-31)
    Fixed:
    - A gap shown as 5 %% instead of 0.05 %%.
    1.0.0 (2027-01-01)
    Added:
    - First.
"""


def test_headings_wrapped_items_and_percent_signs_become_plain_metadata_lines():
    assert _script().metadata_entry(SMALL) == SMALL_ENTRY


def test_only_the_changelog_key_is_replaced_and_qgis_reads_the_text_back():
    script = _script()
    before = ("[general]\nname=x\nabout=first line\n    second line\nchangelog=0.9 (old)\n    - old item\n"
              "tracker=https://example.org\n")
    after = script.with_changelog(before, SMALL)
    assert after == ("[general]\nname=x\nabout=first line\n    second line\n" + SMALL_ENTRY
                     + "tracker=https://example.org\n")
    general = _as_qgis_reads(after)
    assert general["changelog"].splitlines()[2] == "- A gap shown as 5 % instead of 0.05 %."
    assert general["about"] == "first line\nsecond line" and general["tracker"] == "https://example.org"


def test_a_missing_changelog_key_goes_after_about():
    before = "[general]\nname=x\nabout=first line\n    second line\nversion=1.1.0\n"
    assert _script().with_changelog(before, SMALL) == (
        "[general]\nname=x\nabout=first line\n    second line\n" + SMALL_ENTRY + "version=1.1.0\n")
