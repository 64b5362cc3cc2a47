"""One GEOS in the process (issue 21): under qgis_process QGIS's GEOS sits in the global symbol scope.

A shapely built on another GEOS series binds most GEOS functions to QGIS's library and the newest to
its own copy; geometries then come out wrong, sometimes as a GEOSException in the KML writer. These
tests run where that happens: inside qgis_process itself.
"""
import json
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
from cli_helpers import PAPER_CAMERA, QgisProcess, installed, venv_site_packages

PLAN = [*PAPER_CAMERA, "--BASE=-44.2087556,-19.4784191 [EPSG:4326]", "--MAX_UAVS=2", "--SETUP_TIME=4",
        "--MAX_FLIGHT_TIME=30", "--TIME_LIMIT=5"]
KML = "{http://www.opengis.net/kml/2.2}"
REPEATS = 20


def plan_outputs(folder, tag: str) -> list[str]:
    """Every output of a planmission run, the KML included, as qgis_process arguments."""
    layers = [f"--{key}={folder / f'{key.lower()}-{tag}.gpkg'}"
              for key in ("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "OUTPUT_ROWS")]
    return [*layers, f"--OUTPUT_KML={folder / f'plan-{tag}.kml'}"]


def qgis_geos(tool: QgisProcess) -> tuple[int, int]:
    version = tool.run_json("list")["geos_version"]
    return tuple(int(part) for part in version.split(".")[:2])


def test_shapely_reads_a_2d_ring_as_2d_inside_qgis_process(qgis_process):
    report = json.loads(qgis_process.run_json("run", "geosprobe:ring")["results"]["REPORT"])
    assert report["coords"] == [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 0.0]]
    assert report["has_z"] is False and report["has_m"] in (False, None)   # has_m exists from shapely 2.1
    assert tuple(report["shapely_geos"][:2]) == qgis_geos(qgis_process)


def test_plans_that_write_kml_succeed_run_after_run(qgis_process, sample_field, tmp_path):
    """The failure was intermittent (3 of 40 runs): the same plan, written with its KML, again and again."""
    times = set()
    for run in range(REPEATS):
        done = qgis_process.run("--json", "run", "uavcoverage:planmission", f"--INPUT={sample_field}", *PLAN,
                                *plan_outputs(tmp_path, str(run)), check=False)
        assert done.returncode == 0, (f"run {run + 1} of {REPEATS} failed:\n{done.stdout[-2000:]}\n"
                                      f"{done.stderr[-2000:]}")
        times.add(json.loads(done.stdout)["results"]["MISSION_TIME"])
        coordinates = [text for element in ET.parse(tmp_path / f"plan-{run}.kml").iter(f"{KML}coordinates")
                       for text in (element.text or "").split()]
        assert coordinates
        assert not [c for c in coordinates if "nan" in c.lower() or len(c.split(",")) not in (2, 3)]
    assert len(times) == 1, f"the same plan gave different mission times: {sorted(times)}"


@pytest.fixture(scope="module")
def mismatched_shapely(tmp_path_factory, qgis_process) -> str:
    """A shapely wheel series that bundles another GEOS than QGIS's, installed aside (not into the venv)."""
    from uavcoverage.plugin.dependencies import WHEEL_SERIES_FOR_GEOS

    spec = next(spec for series, spec in sorted(WHEEL_SERIES_FOR_GEOS.items(), reverse=True)
                if series != qgis_geos(qgis_process))
    target = tmp_path_factory.mktemp("mismatched-shapely")
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--disable-pip-version-check", "--no-deps",
                    "--target", str(target), spec], check=True, capture_output=True)
    return str(target)


def test_a_shapely_on_another_geos_is_refused_with_both_versions_and_the_fix(mismatched_shapely, sample_field,
                                                                              tmp_path, plugin_zip):
    tool = installed(tmp_path / "profile", plugin_zip, f"{mismatched_shapely}:{venv_site_packages()}")
    ours = ".".join(tool.run_json("list")["geos_version"].split(".")[:2])
    done = tool.run("run", "uavcoverage:planmission", f"--INPUT={sample_field}", *PLAN,
                    *plan_outputs(tmp_path, "refused"), check=False)
    text = done.stdout + done.stderr
    assert done.returncode != 0
    assert f"QGIS runs on GEOS {ours}" in text and mismatched_shapely in text and "pip install" in text
    assert "Traceback" not in text and "GEOSException" not in text
    assert not list(tmp_path.glob("*-refused.*")), "a refused run must write no output"
