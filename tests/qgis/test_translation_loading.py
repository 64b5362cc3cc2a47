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
