"""The .ts catalogue follows the code, and the Portuguese one is really translated."""

import xml.etree.ElementTree as ET

from helpers import REPO, load_script

TS = REPO / "i18n" / "uavcoverage_pt_BR.ts"


def _update_ts():
    return load_script("update_ts")


def test_extraction_finds_core_and_processing_strings():
    strings = _update_ts().source_strings()
    assert "Compute coverage rows" in strings            # tr_noop in a Processing algorithm
    assert "MAX_UAVS must be at least 1." in strings     # tr in the core
    assert len(strings) == len(set(strings))


def test_catalogue_covers_every_string_and_translates_them():
    strings = set(_update_ts().source_strings())
    messages = {m.findtext("source"): m.find("translation") for m in ET.parse(TS).getroot().iter("message")}
    assert set(messages) == strings, "run `make translations` to refresh the catalogue"
    untranslated = [s for s, t in messages.items()
                    if t.get("type") == "unfinished" or not (t.text or "").strip()]
    assert not untranslated, f"{len(untranslated)} untranslated, e.g. {untranslated[:3]}"


def test_placeholders_survive_translation():
    import re

    for message in ET.parse(TS).getroot().iter("message"):
        source, translation = message.findtext("source"), message.findtext("translation") or ""
        assert sorted(re.findall(r"\{[a-z_]+[^}]*\}", source)) == sorted(re.findall(r"\{[a-z_]+[^}]*\}",
                                                                                      translation)), source
