"""A missing or too-old package gives a plain-words message naming it and how to install it."""

import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import shapely
from helpers import REPO
from uavcoverage.plugin.dependencies import (
    GEOMETRY,
    OLDEST_GEOS,
    SOLVERS,
    WHEEL_SERIES_FOR_GEOS,
    Requirement,
    geos_mismatch_message,
    geos_series,
    missing_message,
    refusal_message,
    shapely_fix,
)


def test_installed_requirements_give_no_message():
    assert missing_message(GEOMETRY + SOLVERS) is None


def test_missing_package_is_named_with_pip_and_qpip_instructions():
    message = missing_message((Requirement("no_such_package_xyz", "no-such-package>=1"),))
    assert "no_such_package_xyz" in message
    assert 'pip install --user "no-such-package>=1"' in message
    assert "qpip" in message
    assert "Traceback" not in message


def test_too_old_package_is_reported_with_the_needed_version():
    message = missing_message((Requirement("json", "json>=99", min_major=99),))
    assert "too old" in message and "json>=99" in message


def test_geos_series_reads_major_and_minor():
    assert geos_series("3.11.1-CAPI-1.17.1") == (3, 11)
    assert geos_series("3.14.0dev") == (3, 14)
    assert geos_series("unknown") is None


def test_shapely_on_the_same_geos_series_as_qgis_is_accepted():
    series = "{}.{}.0".format(*shapely.geos_version[:2])
    assert geos_mismatch_message(series) is None


def test_shapely_on_another_geos_series_is_refused_naming_both_and_the_fix():
    other = (3, 14) if tuple(shapely.geos_version[:2]) == (3, 11) else (3, 11)
    message = geos_mismatch_message("{}.{}.1-CAPI-1.17.1".format(*other), platform="linux")
    ours = "{}.{}".format(*shapely.geos_version[:2])
    assert f"GEOS {ours}" in message and "GEOS {}.{}".format(*other) in message
    assert shapely.__version__ in message and os.path.dirname(shapely.__file__) in message
    assert WHEEL_SERIES_FOR_GEOS[other] in message and "python3-shapely" in message
    assert refusal_message(GEOMETRY, "{}.{}.1".format(*other)) == message


def test_the_fix_names_a_source_build_where_no_wheel_bundles_that_geos():
    fix = shapely_fix((3, 12), platform="linux")
    assert "--no-binary shapely" in fix and not any(spec in fix for spec in WHEEL_SERIES_FOR_GEOS.values())
    assert "OSGeo4W" in shapely_fix((3, 12), platform="win32")
    assert "installer" in shapely_fix((3, 13), platform="darwin")


def test_the_wheel_table_holds_for_the_installed_wheel():
    """Where shapely came from a PyPI wheel (its GEOS bundled in shapely.libs), the table names its series."""
    libs = Path(shapely.__file__).parent.parent / "shapely.libs"
    if not libs.is_dir():
        pytest.skip("this shapely is a distribution package built on the system GEOS, not a wheel")
    major, minor = (int(part) for part in shapely.__version__.split(".")[:2])
    spec = WHEEL_SERIES_FOR_GEOS[tuple(shapely.geos_version[:2])]
    assert spec == f"shapely>={major}.{minor},<{major}.{minor + 1}"


def _read_off_shapely(node) -> bool:
    """``shapely.<name>``: an attribute read straight off the module."""
    return isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "shapely"


def _shapely_names_used_by_the_core() -> set[str]:
    names = set()
    for path in (REPO / "plugin" / "core").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if _read_off_shapely(node):
                names.add(node.attr)
            elif isinstance(node, ast.ImportFrom) and node.module == "shapely":
                names.update(alias.name for alias in node.names)
            elif isinstance(node, ast.Attribute):
                names.add(node.attr)  # geometry methods share their names with shapely's functions
    return names


def test_the_core_needs_no_shapely_function_newer_than_the_oldest_geos():
    """shapely marks each function that needs a newer GEOS when its docs are built (SPHINX_DOC_BUILD=1)."""
    probe = ("import json, re, shapely\n"
             "needs = {}\n"
             "for name in dir(shapely):\n"
             "    doc = getattr(getattr(shapely, name), '__doc__', '') or ''\n"
             "    found = re.search(r'requires at least GEOS (\\d+)\\.(\\d+)', doc)\n"
             "    if found: needs[name] = [int(found.group(1)), int(found.group(2))]\n"
             "print(json.dumps(needs))\n")
    done = subprocess.run([sys.executable, "-c", probe], env=dict(os.environ, SPHINX_DOC_BUILD="1"),
                          capture_output=True, text=True, check=True)
    needs = {name: tuple(version) for name, version in json.loads(done.stdout).items()}
    assert "concave_hull" in needs  # the probe reads the marks (GEOS 3.11)
    used = _shapely_names_used_by_the_core()
    too_new = {name: needs[name] for name in used if name in needs and needs[name] > OLDEST_GEOS}
    assert not too_new, f"needs a GEOS newer than {OLDEST_GEOS}: {too_new}"


def test_every_shapely_function_the_core_calls_exists_in_this_shapely():
    for path in (REPO / "plugin" / "core").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if _read_off_shapely(node):
                assert hasattr(shapely, node.attr), (f"{path.name}: shapely.{node.attr} "
                                                     f"({shapely.__version__})")


def _qpip_shapely_requirement(python: str):
    """The one shapely line of requirements.txt that applies on Linux with this Python."""
    from packaging.requirements import Requirement as Pep508

    lines = [line.split(" #")[0].strip() for line in (REPO / "requirements.txt").read_text().splitlines()]
    shapely_lines = [Pep508(line) for line in lines if line.startswith("shapely")]
    environment = {"sys_platform": "linux", "python_version": python, "python_full_version": f"{python}.0"}
    chosen = [req for req in shapely_lines if req.marker is None or req.marker.evaluate(environment)]
    assert len(chosen) == 1, f"Python {python}: {chosen}"
    return chosen[0]


@pytest.mark.parametrize(("python", "geos"), [("3.11", (3, 11)), ("3.13", (3, 13))])
def test_qpip_requirements_pick_the_wheels_of_the_distributions_geos(python, geos):
    """requirements.txt (qpip) on Debian 12 and 13: the wheel series that bundles their GEOS."""
    from packaging.requirements import Requirement as Pep508

    assert _qpip_shapely_requirement(python).specifier == Pep508(WHEEL_SERIES_FOR_GEOS[geos]).specifier


@pytest.mark.parametrize("python", ["3.12", "3.14"])
def test_qpip_requirements_leave_geos_without_a_wheel_to_the_distribution(python):
    """Ubuntu 24.04 (GEOS 3.12) and Debian sid (GEOS 3.15): no wheel matches, any shapely 2 (apt's) is
    kept."""
    requirement = _qpip_shapely_requirement(python)
    assert requirement.specifier.contains("2.0.3") and requirement.specifier.contains("2.2.0")


def test_a_missing_shapely_is_offered_the_wheels_of_qgis_geos_series():
    too_old = Requirement("shapely", "shapely>=2", min_major=99)   # shapely is installed: make it "too old"
    message = missing_message((too_old,), "3.11.1-CAPI-1.17.1")
    assert '"shapely>=2.0,<2.1"' in message and '"shapely>=2"' not in message


def test_a_release_that_reports_no_version_is_judged_by_what_it_has(monkeypatch):
    """Debian sid's shapely 2.2 says "0+unknown"; shapely 1.8 had no top-level get_coordinates."""
    monkeypatch.setattr(shapely, "__version__", "0+unknown")
    assert missing_message(GEOMETRY) is None
    without_the_feature = Requirement("shapely", "shapely>=2", min_major=2,
                                      since_min_major="no_such_function")
    assert "too old" in missing_message((without_the_feature,))
