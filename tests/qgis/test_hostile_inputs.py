"""Hostile input to ``planmission`` and ``exportkml``: refused in words naming the parameter, nothing
written, never a traceback."""

import processing
import pytest
from plan_check import KML, PAPER_CAMERA, small_square
from qgis.core import QgsProcessingException

FLEET = {"MAX_UAVS": 2, "OPERATORS": 1, "SETUP_TIME": 4, "MAX_FLIGHT_TIME": 20, "SPEED": 15, "TIME_LIMIT": 2}


def outputs(tmp_path):
    return {"OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"),
            "OUTPUT_WAYPOINTS": str(tmp_path / "waypoints.gpkg"),
            "OUTPUT_ROWS": str(tmp_path / "rows.gpkg"), "OUTPUT_KML": str(tmp_path / "plan.kml")}


def refused(params, tmp_path, *names, algorithm="uavcoverage:planmission"):
    """Run, expect a refusal naming every one of ``names``, and check nothing was written."""
    with pytest.raises(QgsProcessingException) as caught:
        processing.run(algorithm, params)
    message = str(caught.value)
    assert "Traceback" not in message
    for name in names:
        assert name in message
    assert list(tmp_path.iterdir()) == []
    return message


@pytest.mark.parametrize("base", ["nan,nan", "-44,100 [EPSG:4326]", "1e308,1e308", "200,-20 [EPSG:4326]",
                                  "inf,0 [EPSG:32723]"])
def test_impossible_base_is_refused(plugin, tmp_path, base):
    params = {"INPUT": small_square(), "BASE": base, **PAPER_CAMERA, **FLEET, **outputs(tmp_path)}
    refused(params, tmp_path, "BASE")


@pytest.mark.parametrize("change, name", [({"SWEEP_ANGLE": "east"}, "SWEEP_ANGLE"),
                                          ({"ALTITUDE": "high"}, "ALTITUDE"),
                                          ({"MAX_UAVS": "three"}, "MAX_UAVS")])
def test_text_in_a_number_is_refused(plugin, tmp_path, change, name):
    params = {"INPUT": small_square(), "BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, **FLEET,
              **outputs(tmp_path), **change}
    message = refused(params, tmp_path, name)
    assert "number" in message and str(next(iter(change.values()))) in message


@pytest.mark.parametrize("first, second, suffix", [("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "out.gpkg"),
                                                   ("OUTPUT_ROWS", "OUTPUT_KML", "out.gpkg")])
def test_two_outputs_on_one_file_are_refused(plugin, tmp_path, first, second, suffix):
    params = {"INPUT": small_square(), "BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, **FLEET,
              **outputs(tmp_path)}
    params[first] = str(tmp_path / suffix) + "|layername=a"
    params[second] = str(tmp_path / "." / suffix)
    refused(params, tmp_path, first, second)


def test_kmz_output_is_a_zip_holding_doc_kml(plugin, tmp_path, sample_field, sample_base_layer):
    import xml.etree.ElementTree as ET
    import zipfile

    point = next(sample_base_layer.getFeatures()).geometry().asPoint()
    base = f"{point.x()},{point.y()} [{sample_base_layer.crs().authid()}]"
    params = {"INPUT": sample_field, "BASE": base, **PAPER_CAMERA, **FLEET, **outputs(tmp_path),
              "OUTPUT_KML": str(tmp_path / "plan.kmz")}
    result = processing.run("uavcoverage:planmission", params)
    with zipfile.ZipFile(result["OUTPUT_KML"]) as archive:
        assert archive.namelist() == ["doc.kml"]
        root = ET.fromstring(archive.read("doc.kml"))
    assert root.tag == f"{KML}kml"
    assert len(list(root.iter(f"{KML}Folder"))) == result["UAVS_USED"] >= 1
