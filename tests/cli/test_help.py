"""`qgis_process help` as a script writer reads it: each parameter explained once, under the parameter
(the description is the summary and the Method paragraph), and the toolbox group and search tags."""

import pytest

ALGORITHMS = ("planmission", "coveragerows", "exportkml", "exportmission")


@pytest.mark.parametrize("name", ALGORITHMS)
def test_each_parameters_help_is_printed_exactly_once(qgis_process, name):
    details = qgis_process.run_json("help", f"uavcoverage:{name}")
    text = qgis_process.run("help", f"uavcoverage:{name}").stdout
    helps = {param: definition["help"] for param, definition in details["parameters"].items()}
    assert len(helps) >= 4 and all(helps.values()), helps
    for param, help_text in helps.items():
        assert text.count(help_text) == 1, f"{param}'s help appears {text.count(help_text)} times"
    sections = text.split("\nArguments\n")
    assert len(sections) == 2
    description = sections[0]
    assert not any(help_text in description for help_text in helps.values())


def test_the_algorithms_sit_in_two_groups_and_carry_the_drone_tags(qgis_process):
    """Group names are translated (the ids are "missionplanning" and "export"); the English tags stay
    beside translated ones, so a script or a search in any language finds them."""
    details = {name: qgis_process.run_json("help", f"uavcoverage:{name}")["algorithm_details"]
               for name in ALGORITHMS}
    groups = {name: detail["group"] for name, detail in details.items()}
    assert all(groups.values()) and groups["planmission"] == groups["coveragerows"]
    assert groups["exportkml"] == groups["exportmission"] != groups["planmission"]
    for detail in details.values():
        assert set(detail["tags"]) >= {"drone", "UAV", "survey", "photogrammetry", "mission", "flight plan"}
    assert "QGroundControl" in details["exportmission"]["tags"] and "KML" in details["exportkml"]["tags"]
