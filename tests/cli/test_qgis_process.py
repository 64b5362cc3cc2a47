"""The provider under qgis_process: enable, list, help, run — as a script user drives it, on the plugin
installed from the zip ``make package`` builds."""

import json
import sqlite3
import zipfile

import pytest
from cli_helpers import PAPER_CAMERA, PLUGIN, installed


def gpkg_count(path, table) -> int:
    with sqlite3.connect(path) as db:
        return db.execute(f'SELECT COUNT(*) FROM "{table}"').fetchone()[0]


def test_list_shows_the_provider_and_its_algorithms(qgis_process):
    out = qgis_process.run("list").stdout
    assert "UAV Coverage Planner" in out
    assert "uavcoverage:coveragerows" in out and "uavcoverage:planmission" in out


def test_help_lists_every_parameter_with_its_help(qgis_process):
    out = qgis_process.run("help", "uavcoverage:planmission").stdout
    for name in ("INPUT", "BASE", "MAX_UAVS", "OPERATORS", "SETUP_TIME", "MAX_FLIGHT_TIME", "SPEED", "FLEET",
                 "AVOID_DIAGONALS", "BALANCING", "SOLVER", "TIME_LIMIT", "MIP_GAP", "OUTPUT_ROUTES"):
        assert name in out
    assert "t_s·ceil(k/O)" in out


def test_coverage_rows_run_writes_the_expected_rows(qgis_process, sample_field, tmp_path):
    out = tmp_path / "rows.gpkg"
    result = qgis_process.run_json("run", "uavcoverage:coveragerows", f"--INPUT={sample_field}",
                                   *PAPER_CAMERA, f"--OUTPUT={out}")
    assert result["results"]["ROW_COUNT"] == 9
    assert gpkg_count(out, "rows") == 9


def test_plan_mission_run_writes_geopackages_and_valid_json(qgis_process, sample_field, tmp_path):
    outputs = {key: tmp_path / f"{key.lower()}.gpkg"
               for key in ("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "OUTPUT_ROWS")}
    done = qgis_process.run("--json", "run", "uavcoverage:planmission", f"--INPUT={sample_field}",
                            *PAPER_CAMERA, "--BASE=-44.2087556,-19.4784191 [EPSG:4326]", "--MAX_UAVS=2",
                            "--SETUP_TIME=4", "--MAX_FLIGHT_TIME=30", "--TIME_LIMIT=20",
                            *(f"--{key}={path}" for key, path in outputs.items()))
    result = json.loads(done.stdout)["results"]
    assert result["UAVS_USED"] in (1, 2)
    assert gpkg_count(outputs["OUTPUT_ROUTES"], "output_routes") == result["UAVS_USED"]
    assert gpkg_count(outputs["OUTPUT_ROWS"], "output_rows") == 9
    # the default flight model: each row lead_in, row_start, row_end, lead_out; each UAV base, climb,
    # approach, base
    assert gpkg_count(outputs["OUTPUT_WAYPOINTS"], "output_waypoints") == 9 * 4 + 4 * result["UAVS_USED"]


def test_the_text_results_of_a_plan_of_sorties_print_every_number(qgis_process, tmp_path):
    """Without --json, qgis_process prints each result as NAME:<tab>value; a numpy number was printed empty
    (GAP and LOWER_BOUND of a plan of sorties whose bound is the LP work bound's: 41 rows 1.5 km from the
    base, as tests/unit/test_sorties.py's far rows)."""
    field = tmp_path / "field.geojson"
    corners = [[500000, 7400000], [500400, 7400000], [500400, 7401600], [500000, 7401600], [500000, 7400000]]
    utm_23s = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32723"}}
    field.write_text(json.dumps({"type": "FeatureCollection", "crs": utm_23s,
                                 "features": [{"type": "Feature", "properties": {},
                                               "geometry": {"type": "Polygon", "coordinates": [corners]}}]}))
    outputs = [f"--{key}={tmp_path / key.lower()}.gpkg" for key in ("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS",
                                                                   "OUTPUT_ROWS")]
    done = qgis_process.run("run", "uavcoverage:planmission", f"--INPUT={field}",
                            "--BASE=500200,7398500 [EPSG:32723]", "--SENSOR_WIDTH=6.17", "--FOCAL_LENGTH=5",
                            "--ALTITUDE=46", "--SIDE_OVERLAP=30", "--SWEEP_ANGLE=90", "--SPEED=12",
                            "--MAX_FLIGHT_TIME=15", "--MAX_UAVS=3", "--OPERATORS=2", "--SETUP_TIME=3",
                            "--BATTERIES=4", "--SWAP_TIME=2", "--TIME_LIMIT=5", *outputs)
    printed = dict(line.split(":\t", 1) for line in done.stdout.split("Results", 1)[1].splitlines()
                   if ":\t" in line)
    lower, gap, mission = (float(printed[key]) for key in ("LOWER_BOUND", "GAP", "MISSION_TIME"))
    assert 0 < lower <= mission and gap == pytest.approx(100 * (mission - lower) / mission, abs=1e-6)


def test_bad_value_gives_a_message_not_a_traceback(qgis_process, sample_field, tmp_path):
    done = qgis_process.run("run", "uavcoverage:coveragerows", f"--INPUT={sample_field}", *PAPER_CAMERA[:2],
                            "--ALTITUDE=0", f"--OUTPUT={tmp_path / 'rows.gpkg'}", check=False)
    assert done.returncode != 0
    assert "ALTITUDE" in done.stdout + done.stderr
    assert "Traceback" not in done.stdout + done.stderr
    assert not (tmp_path / "rows.gpkg").exists()


def test_missing_python_packages_are_named_in_plain_words(tmp_path, sample_field, plugin_zip):
    """QGIS's own Python has no pulp (nor shapely on Debian 12): a user who has not installed the
    dependencies. Debian 13 and sid's QGIS Python may already have shapely and pyproj from apt."""
    bare = installed(tmp_path / "profile", plugin_zip, python_path=None)
    assert "uavcoverage:planmission" in bare.run("list").stdout      # the provider still loads
    done = bare.run("run", "uavcoverage:planmission", f"--INPUT={sample_field}", *PAPER_CAMERA,
                    "--BASE=-44.2087556,-19.4784191 [EPSG:4326]",
                    *(f"--{key}={tmp_path / key.lower()}.gpkg"
                      for key in ("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "OUTPUT_ROWS")), check=False)
    text = done.stdout + done.stderr
    assert done.returncode != 0
    assert "pulp is not installed" in text and '"pulp>=2.8,<5"' in text
    assert "pip install" in text and "qpip" in text
    assert "Traceback" not in text
    assert not list(tmp_path.glob("output_*.gpkg"))


def test_the_installed_plugin_is_the_package_zip_with_its_translations_only(plugin_zip, qgis_process):
    """What `make package` ships (the committed tree and the compiled .qm) is what every test here runs."""
    with zipfile.ZipFile(plugin_zip) as archive:
        files = {name for name in archive.namelist() if not name.endswith("/")}
    assert {"uavcoverage/metadata.txt", "uavcoverage/__init__.py",
            "uavcoverage/i18n/uavcoverage_pt_BR.qm"} <= files
    assert not [name for name in files if not name.startswith("uavcoverage/")]
    assert not [name for name in files if name.startswith(("uavcoverage/tests/", "uavcoverage/bench/",
                                                           "uavcoverage/scripts/"))]
    # the session's profile holds that zip and nothing else of ours (Python adds __pycache__ on import)
    here = {path.relative_to(qgis_process.plugins).as_posix()
            for path in (qgis_process.plugins / PLUGIN).rglob("*")
            if path.is_file() and "__pycache__" not in path.parts}
    assert here == files
