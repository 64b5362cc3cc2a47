"""As users script and read it: Portuguese under a Brazilian locale, enumerations by name (issue 14)."""

import pytest
from cli_helpers import PAPER_CAMERA, installed, venv_site_packages

TITLE_PT = "Calcular faixas de cobertura"   # "Compute coverage rows" in i18n/uavcoverage_pt_BR.ts


def test_a_brazilian_system_locale_shows_portuguese_without_any_qgis_setting(tmp_path, plugin_zip):
    """QGIS then reports the locale as "pt": the plugin must still find its pt_BR catalogue."""
    tool = installed(tmp_path / "profile", plugin_zip, venv_site_packages())
    tool.env.update(LANG="pt_BR.UTF-8", LANGUAGE="pt_BR")
    tool.env.pop("LC_ALL", None)
    assert TITLE_PT in tool.run("help", "uavcoverage:coveragerows").stdout


def test_the_qgis_locale_setting_shows_portuguese_under_an_english_system(tmp_path, plugin_zip):
    tool = installed(tmp_path / "profile", plugin_zip, venv_site_packages())
    tool.env.update(LANG="C.UTF-8")
    tool.env.pop("LC_ALL", None)
    assert TITLE_PT not in tool.run("help", "uavcoverage:coveragerows").stdout
    settings = tool.profile / "profiles" / "default" / "QGIS" / "QGIS3.ini"
    with open(settings, "a", encoding="utf-8") as ini:
        ini.write("\n[locale]\noverrideFlag=true\nuserLocale=pt_BR\n")
    assert TITLE_PT in tool.run("help", "uavcoverage:coveragerows").stdout


@pytest.mark.parametrize(("name", "index"), [("exact", 0), ("hull", 1)])
def test_an_enumeration_takes_its_name_as_it_takes_its_number(qgis_process, sample_field, tmp_path, name,
                                                              index):
    by_name, by_number = (
        qgis_process.run_json("run", "uavcoverage:coveragerows", f"--INPUT={sample_field}", *PAPER_CAMERA,
                              f"--AREA_MODE={value}",
                              f"--OUTPUT={tmp_path / f'rows-{value}.gpkg'}")["results"]
        for value in (name, index))
    assert by_name["ROW_COUNT"] == by_number["ROW_COUNT"] == 9
    assert by_name["SWEEP_ANGLE"] == by_number["SWEEP_ANGLE"]


def test_an_unknown_name_lists_the_options(qgis_process, sample_field, tmp_path):
    done = qgis_process.run("run", "uavcoverage:coveragerows", f"--INPUT={sample_field}", *PAPER_CAMERA,
                            "--AREA_MODE=convex", f"--OUTPUT={tmp_path / 'rows.gpkg'}", check=False)
    text = done.stdout + done.stderr
    assert done.returncode != 0 and "exact, hull" in text and "Traceback" not in text
    assert not (tmp_path / "rows.gpkg").exists()
