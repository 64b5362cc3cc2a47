"""The provider under qgis_process: enable, list, help, run — as a script user drives it."""

import json
import sqlite3
import zipfile

from conftest import QgisProcess, venv_site_packages

PAPER_CAMERA = ["--SENSOR_WIDTH=6.17", "--FOCAL_LENGTH=5.0", "--ALTITUDE=120", "--SIDE_OVERLAP=30"]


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
    assert gpkg_count(outputs["OUTPUT_WAYPOINTS"], "output_waypoints") == 9 * 2 + 2 * result["UAVS_USED"]


def test_bad_value_gives_a_message_not_a_traceback(qgis_process, sample_field, tmp_path):
    done = qgis_process.run("run", "uavcoverage:coveragerows", f"--INPUT={sample_field}", *PAPER_CAMERA[:2],
                            "--ALTITUDE=0", f"--OUTPUT={tmp_path / 'rows.gpkg'}", check=False)
    assert done.returncode != 0
    assert "ALTITUDE" in done.stdout + done.stderr
    assert "Traceback" not in done.stdout + done.stderr
    assert not (tmp_path / "rows.gpkg").exists()


def test_missing_python_packages_are_named_in_plain_words(tmp_path, sample_field):
    """QGIS's own Python has no shapely or pulp: exactly a user who has not installed the dependencies."""
    from conftest import stage_copy

    plugins = tmp_path / "plugins"
    stage_copy(plugins)
    bare = QgisProcess(tmp_path / "profile", plugins, python_path=None)
    bare.run("plugins", "enable", "uavcoverage")
    assert "uavcoverage:planmission" in bare.run("list").stdout      # the provider still loads
    done = bare.run("run", "uavcoverage:coveragerows", f"--INPUT={sample_field}", *PAPER_CAMERA,
                    f"--OUTPUT={tmp_path / 'rows.gpkg'}", check=False)
    text = done.stdout + done.stderr
    assert done.returncode != 0
    assert "shapely" in text and "pip install" in text and "qpip" in text
    assert "Traceback" not in text


def test_package_zip_installs_into_a_profile_and_runs(tmp_path, sample_field):
    import subprocess
    import sys
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]
    zip_path = tmp_path / "uavcoverage.zip"
    subprocess.run([sys.executable, str(repo / "scripts" / "package.py"), str(zip_path)], check=True,
                   capture_output=True)
    profile = tmp_path / "profile"
    plugins = profile / "profiles" / "default" / "python" / "plugins"
    with zipfile.ZipFile(zip_path) as archive:
        names = archive.namelist()
        assert "uavcoverage/metadata.txt" in names and "uavcoverage/i18n/uavcoverage_pt_BR.qm" in names
        assert not [n for n in names if n.startswith(("uavcoverage/tests/", "uavcoverage/bench/"))]
        archive.extractall(plugins)
    installed = QgisProcess(profile, None, venv_site_packages())
    installed.run("plugins", "enable", "uavcoverage")
    result = installed.run_json("run", "uavcoverage:coveragerows", f"--INPUT={sample_field}", *PAPER_CAMERA,
                                f"--OUTPUT={tmp_path / 'rows.gpkg'}")
    assert result["results"]["ROW_COUNT"] == 9


