"""The plugin loads the compiled Portuguese catalogue when QGIS runs in Brazilian Portuguese."""

from qgis.core import QgsApplication, QgsSettings
from uavcoverage.plugin.core import i18n as text
from uavcoverage.plugin.plugin import UavCoveragePlugin, translation_file


def test_brazilian_locale_translates_core_and_processing_strings(plugin):
    settings = QgsSettings()
    saved = (settings.value("locale/overrideFlag"), settings.value("locale/userLocale"))
    settings.setValue("locale/overrideFlag", True)
    settings.setValue("locale/userLocale", "pt_BR")
    try:
        assert QgsApplication.locale() == "pt_BR"
        assert translation_file("pt_BR").endswith("uavcoverage_pt_BR.qm")
        brazilian = UavCoveragePlugin(None)
        try:
            translated = text.tr("Compute coverage rows")
            assert translated and translated != "Compute coverage rows"
        finally:
            brazilian.unload()
    finally:
        settings.setValue("locale/overrideFlag", saved[0] if saved[0] is not None else False)
        settings.setValue("locale/userLocale", saved[1] if saved[1] is not None else "")
    assert text.tr("Compute coverage rows") == "Compute coverage rows"


def test_the_catalogue_is_found_from_region_to_language_and_back(tmp_path):
    """QGIS says "pt" when it follows LANG=pt_BR.UTF-8, "pt_BR" when the user chose it in its settings."""
    for name in ("uavcoverage_pt_BR.qm", "uavcoverage_de.qm", "other_fr.qm"):
        (tmp_path / name).write_bytes(b"")
    folder = str(tmp_path)
    for locale in ("pt_BR", "pt_BR.UTF-8", "pt", "pt_PT", "pt-BR"):
        assert translation_file(locale, folder) == str(tmp_path / "uavcoverage_pt_BR.qm"), locale
    assert translation_file("de_AT.UTF-8", folder) == str(tmp_path / "uavcoverage_de.qm")
    for locale in ("en_US", "fr", "", "C"):
        assert translation_file(locale, folder) is None, locale
