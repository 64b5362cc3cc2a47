"""Every algorithm the provider offers, in toolbox order."""

from .coverage_rows import CoverageRowsAlgorithm
from .export_kml import ExportKmlAlgorithm
from .export_mission import ExportMissionAlgorithm
from .plan_mission import PlanMissionAlgorithm

ALGORITHMS = (PlanMissionAlgorithm, CoverageRowsAlgorithm, ExportKmlAlgorithm, ExportMissionAlgorithm)
