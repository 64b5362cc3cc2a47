"""Every algorithm the provider offers, in toolbox order."""

from .coverage_rows import CoverageRowsAlgorithm
from .plan_mission import PlanMissionAlgorithm

ALGORITHMS = (PlanMissionAlgorithm, CoverageRowsAlgorithm)
