"""How users find and read the algorithms: toolbox groups, search tags, and help that says each thing once
(issue "Runs where QGIS users are")."""

import re

import pytest
from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QModelIndex

GROUPS = {"planmission": "missionplanning", "coveragerows": "missionplanning", "exportkml": "export",
          "exportmission": "export"}
COMMON_TAGS = {"drone", "UAV", "survey", "photogrammetry", "mission", "flight plan"}
OWN_TAGS = {"planmission": {"coverage", "rows"}, "coveragerows": {"coverage", "rows"},
            "exportkml": {"KML", "Google Earth"},
            "exportmission": {"QGroundControl", "MAVLink", "ArduPilot"}}
PAPER_NOTATION = re.compile(r"\beqs?\.|§|\bt_s\b|\bL_k\b|\bd_k\b|ρ|ceil\(|\bconstraints? \d")
"""Equation numbers, sections and the paper's symbols: the Method paragraph's business, not a parameter's."""


def toolbox_search(text: str) -> set[str]:
    """The algorithm ids the Processing toolbox lists when ``text`` is typed into its search box."""
    from qgis.gui import QgsProcessingToolboxProxyModel

    model = QgsProcessingToolboxProxyModel(None, QgsApplication.processingRegistry())
    model.setFilterString(text)
    found = set()

    def walk(parent):
        for row in range(model.rowCount(parent)):
            index = model.index(row, 0, parent)
            algorithm = model.toolboxModel().algorithmForIndex(model.mapToSource(index))
            if algorithm is not None:
                found.add(algorithm.id())
            walk(index)

    walk(QModelIndex())
    return found


def test_every_algorithm_sits_in_its_group(provider):
    algorithms = provider.algorithms()
    assert {alg.name(): alg.groupId() for alg in algorithms} == GROUPS
    names = {alg.groupId(): alg.group() for alg in algorithms}
    assert names == {"missionplanning": "Mission planning", "export": "Export"}


def test_every_algorithm_carries_the_common_tags_and_its_own(provider):
    for alg in provider.algorithms():
        tags = set(alg.tags())
        assert tags >= COMMON_TAGS, (alg.name(), COMMON_TAGS - tags)
        assert tags >= OWN_TAGS[alg.name()], (alg.name(), OWN_TAGS[alg.name()] - tags)


def test_searching_the_toolbox_for_drone_finds_every_algorithm(provider):
    """No title says "drone": the toolbox finds them by their tags."""
    assert not any("drone" in alg.displayName().lower() for alg in provider.algorithms())
    assert toolbox_search("drone") >= {alg.id() for alg in provider.algorithms()}
    assert toolbox_search("QGroundControl") & {alg.id() for alg in provider.algorithms()} == {
        "uavcoverage:exportmission"}


def test_translated_tags_keep_the_english_ones_beside_them(provider, monkeypatch):
    from uavcoverage.plugin.core import i18n

    monkeypatch.setattr(i18n, "_translate", lambda text: {"UAV": "VANT", "survey": "levantamento"}.get(text,
                                                                                                       text))
    tags = provider.algorithm("planmission").tags()
    assert {"VANT", "UAV", "levantamento", "survey", "drone"} <= set(tags)
    assert tags.index("VANT") < tags.index("UAV")        # the user's language first
    assert len(tags) == len(set(tags))


@pytest.mark.parametrize("name", sorted(GROUPS))
def test_the_help_is_the_summary_then_one_method_paragraph_without_any_parameter_help(provider, name):
    alg = provider.algorithm(name)
    text = alg.shortHelpString()
    summary, method = text.split("<br><br>")
    assert summary == alg.summary and method.startswith("<b>Method</b>: ") and alg.method in method
    if name in ("planmission", "coveragerows"):
        assert "eqs. 1–4" in alg.method or "(eq. 1)" in alg.method
    for param in alg.parameterDefinitions():
        assert param.help() and param.help() not in text, f"{name} repeats the help of {param.name()}"


def test_the_dialog_shows_each_parameters_help_as_its_tooltip(provider):
    for alg in provider.algorithms():
        for param in alg.parameterDefinitions():
            assert param.help() in param.toolTip(), (alg.name(), param.name())


@pytest.mark.parametrize("name", sorted(GROUPS))
def test_parameter_help_is_written_for_the_pilot_without_the_papers_notation(provider, name):
    for param in provider.algorithm(name).parameterDefinitions():
        assert not PAPER_NOTATION.search(param.help()), (name, param.name(), param.help())


UNITS = {"TERRAIN_SPACING": "metres", "MIN_CLEARANCE": "metres",
         "SENSOR_WIDTH": "millimetres", "FOCAL_LENGTH": "millimetres", "SENSOR_HEIGHT": "millimetres",
         "ALTITUDE": "metres", "SIDE_OVERLAP": "percent", "FRONT_OVERLAP": "percent",
         "SWEEP_ANGLE": "degrees", "IMAGE_WIDTH": "pixels", "SETUP_TIME": "Minutes",
         "MAX_FLIGHT_TIME": "Minutes", "SPEED": "metres per second", "TIME_LIMIT": "Seconds",
         "MIP_GAP": "percentage", "IMAGE_HEIGHT": "pixels", "MAX_BANK": "degrees", "TURN_RADIUS": "metres",
         "LEAD_IN": "metres", "CLIMB_RATE": "metres per second", "DESCENT_RATE": "metres per second",
         "ACCELERATION": "metres per second squared", "BATTERY_RESERVE": "percent",
         "LANDING_HEADING": "degrees", "SEPARATION": "metres", "ALTITUDE_STEP": "metres",
         "LAUNCH_INTERVAL": "seconds", "LANDING_INTERVAL": "seconds", "POSITION_STEP": "seconds",
         "TARGET_GSD": "centimetres per pixel", "SWAP_TIME": "Minutes", "CHARGE_TIME": "Minutes"}
COUNTS = {"MAX_ROWS", "MAX_UAVS", "OPERATORS", "BATTERIES", "CHARGERS"}


def test_every_number_says_its_unit_and_what_is_typical(provider):
    numbers = {param.name(): param.help() for alg in provider.algorithms()
               for param in alg.parameterDefinitions() if param.type() == "number"}
    assert set(numbers) == set(UNITS) | COUNTS
    for name, text in numbers.items():
        assert name in COUNTS or UNITS[name] in text, (name, text)
        assert re.search(r"[Tt]ypical|[Tt]he default", text), (name, text)


def test_the_planner_method_keeps_the_papers_setup_term(provider):
    assert "t_s·ceil(k/O) (eq. 7)" in provider.algorithm("planmission").shortHelpString()
