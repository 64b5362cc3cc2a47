"""QGIS-layer fixtures: the plugin loaded the way QGIS loads it, and the sample area."""

import importlib
from pathlib import Path

import pytest
from qgis.core import QgsApplication, QgsVectorLayer
from uavcoverage.plugin.metadata import read_metadata

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "resources" / "sample" / "field.gpkg"


@pytest.fixture(scope="session")
def plugin(qgis_processing, qgis_iface):
    """``classFactory(iface).initProcessing()``, as QGIS and qgis_process do; unloaded at the end."""
    package = importlib.import_module("uavcoverage")
    instance = package.classFactory(qgis_iface)
    instance.initProcessing()
    yield instance
    instance.unload()


@pytest.fixture()
def provider(plugin):
    return QgsApplication.processingRegistry().providerById("uavcoverage")


@pytest.fixture(scope="session")
def metadata():
    return read_metadata()


@pytest.fixture(scope="session")
def sample_gpkg() -> Path:
    """resources/sample/field.gpkg: layers "field" (the area) and "base" (the launch point)."""
    return SAMPLE


@pytest.fixture()
def sample_field(sample_gpkg):
    return f"{sample_gpkg}|layername=field"


@pytest.fixture()
def sample_base_layer(sample_gpkg):
    layer = QgsVectorLayer(f"{sample_gpkg}|layername=base", "base", "ogr")
    assert layer.isValid()
    return layer
