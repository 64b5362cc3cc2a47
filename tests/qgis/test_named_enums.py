"""Enumerations take a name as well as a number (issue 14): ``AREA_MODE=hull`` is ``AREA_MODE=1``."""

import processing
import pytest
from plan_check import PAPER_CAMERA, memory_polygon
from qgis.core import QgsProcessingException

U_SHAPE = "POLYGON((0 0, 900 0, 900 900, 600 900, 600 300, 300 300, 300 900, 0 900, 0 0))"


def u_shaped_field():
    return memory_polygon(U_SHAPE)


def rows(area_mode, tmp_path, tag) -> dict:
    return processing.run("uavcoverage:coveragerows", {
        "INPUT": u_shaped_field(), **PAPER_CAMERA, "SWEEP_ANGLE": 90, "AREA_MODE": area_mode,
        "OUTPUT": str(tmp_path / f"rows-{tag}.gpkg")})


def test_a_name_chooses_the_same_option_as_its_number(provider, tmp_path):
    exact, hull = rows("exact", tmp_path, "exact"), rows("hull", tmp_path, "hull")
    assert rows(0, tmp_path, "zero")["ROW_COUNT"] == exact["ROW_COUNT"]
    assert rows("1", tmp_path, "one")["ROW_COUNT"] == hull["ROW_COUNT"]
    assert exact["ROW_COUNT"] != hull["ROW_COUNT"]   # rows across both prongs split only in exact mode


def test_an_unknown_name_is_refused_listing_every_option(provider, tmp_path):
    with pytest.raises(QgsProcessingException) as caught:
        rows("convex", tmp_path, "bad")
    message = str(caught.value)
    assert "AREA_MODE" in message and "exact, hull" in message and "convex" in message


def test_every_enumeration_lists_its_names_in_its_help(provider):
    from uavcoverage.plugin.processing.named_enum import NamedEnumParameter

    enums = [param for algorithm in provider.algorithms() for param in algorithm.parameterDefinitions()
             if param.type() == "enum"]
    assert {param.name() for param in enums} >= {"AREA_MODE", "BALANCING", "FORMULATION", "SOLVER", "FORMAT"}
    for param in enums:
        assert isinstance(param, NamedEnumParameter), param.name()
        assert ", ".join(param.names) in param.help()
        assert len(param.names) == len(param.options())
