"""The plugin as QGIS sees it: metadata, provider registration, algorithms, help text."""

import re

from qgis.core import Qgis, QgsApplication


def test_metadata_declares_supported_qgis_range(metadata):
    assert metadata["qgisminimumversion"] == "3.22"
    assert metadata["qgismaximumversion"] == "4.99"
    assert metadata["hasprocessingprovider"] == "yes"
    assert metadata["supportsqt6"].lower() == "true"
    for package in ("shapely", "pyproj", "pulp", "highspy"):
        assert package in metadata["about"]
    assert "pip install" in metadata["about"] and "qpip" in metadata["about"]


def test_running_qgis_is_within_the_declared_range(metadata):
    def as_int(version):
        major, minor = (int(part) for part in version.split(".")[:2])
        return major * 10000 + minor * 100

    assert as_int(metadata["qgisminimumversion"]) <= Qgis.QGIS_VERSION_INT < as_int(
        metadata["qgismaximumversion"]) + 100


def test_provider_is_registered_with_version_from_metadata(provider, metadata):
    assert provider is not None
    assert provider.id() == "uavcoverage"
    assert provider.versionInfo() == metadata["version"]
    assert not provider.icon().isNull()


def test_every_algorithm_has_help_for_every_parameter(provider):
    algorithms = provider.algorithms()
    assert {alg.name() for alg in algorithms} >= {"coveragerows"}
    for alg in algorithms:
        assert re.fullmatch(r"[a-z]+", alg.name())
        assert alg.shortHelpString()
        for param in alg.parameterDefinitions():
            assert param.help(), f"{alg.id()} {param.name()} has no help text"
            assert re.fullmatch(r"[A-Z_]+", param.name())


def test_unload_removes_the_provider_and_init_restores_it(plugin):
    registry = QgsApplication.processingRegistry()
    plugin.unload()
    assert registry.providerById("uavcoverage") is None
    plugin.initProcessing()
    assert registry.providerById("uavcoverage") is not None


def test_every_algorithm_refuses_to_run_beside_a_shapely_on_another_geos(provider, monkeypatch):
    """QGIS's GEOS series and shapely's must agree (issue 21): canExecute says why and how to fix it."""
    import shapely
    from qgis.core import Qgis

    qgis_series = tuple(int(part) for part in Qgis.geosVersion().split("-")[0].split(".")[:2])
    for algorithm in provider.algorithms():
        assert algorithm.canExecute() == (True, "")
    monkeypatch.setattr(shapely, "geos_version", (qgis_series[0], qgis_series[1] + 1, 0))
    for algorithm in provider.algorithms():
        allowed, message = algorithm.canExecute()
        assert allowed is False, algorithm.id()
        assert "QGIS runs on GEOS {}.{}".format(*qgis_series) in message
        assert f"GEOS {qgis_series[0]}.{qgis_series[1] + 1}" in message
