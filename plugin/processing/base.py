"""What every algorithm of the provider shares: naming, icon, help text, dependency checks, errors.

Subclasses declare ``algorithm_id``, ``title``, ``summary``, ``method``, ``requirements``, their toolbox
group (``group_id``) and their own search ``keywords``, add parameters with :meth:`UavAlgorithm.add`, and
implement :meth:`UavAlgorithm.execute`. Errors the core raises in words (:class:`PlanningError`) reach the
user as a ``QgsProcessingException`` with that text, never as a traceback.

The help has two places and says each thing once: ``shortHelpString`` (the dialog's side panel, the
description of ``qgis_process help``) is the summary for the user and one *Method* paragraph in the
paper's notation; each parameter's own help (its tooltip in the dialog, printed under it by
``qgis_process help``) says what it does for the flight, in which unit, and a typical value.
"""

from __future__ import annotations

import math
import os
import re
from typing import ClassVar

from qgis.core import (
    Qgis,
    QgsProcessing,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterNumber,
    QgsProperty,
)
from qgis.PyQt.QtGui import QIcon

from ..core.errors import PlanningError, SolveCancelled
from ..core.i18n import tr, tr_noop
from ..dependencies import GEOMETRY, refusal_message
from .compat import FLAG_ADVANCED
from .named_enum import NamedEnumParameter
from .qgis_io import python_value
from .staging import StagedOutputs, raw_destination
from .styling import attach_post_processors, embed_default_styles

ICON_PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                         "resources", "icon.svg")

TEMPORARY_OUTPUT = QgsProcessing.TEMPORARY_OUTPUT
PROVIDER_URI = re.compile(r"^[A-Za-z][\w+.-]+:")
"""A destination that is no file: memory:, postgres:, spatialite:, a URL (a drive letter is one letter)."""

GROUPS = {"missionplanning": tr_noop("Mission planning"), "export": tr_noop("Export")}
"""Toolbox group id → its name (translated when shown). Ids are stable: models and scripts may use them."""

COMMON_TAGS = (tr_noop("drone"), tr_noop("UAV"), "UAS", tr_noop("survey"), tr_noop("photogrammetry"),
               tr_noop("mission"), tr_noop("flight plan"), tr_noop("aerial mapping"))
"""Search tags of every algorithm. Words go through tr_noop; names (UAS, KML, MAVLink ...) are the same in
every language and stay plain."""


def user_message(error: PlanningError) -> str:
    """The core's message, led by the parameter it is about when the text does not already name it."""
    message = str(error)
    if error.parameter and error.parameter not in message:
        return f"{error.parameter}: {message}"
    return message


def number_refusal(param, raw) -> str | None:
    """Why ``raw`` is no value for the number parameter ``param`` (not a number, or out of its range), or
    None. An empty value is left to QGIS (allowed when the parameter is optional); so is a data-defined
    value (a QgsProperty), which only the run evaluates."""
    if raw is None or raw == "" or isinstance(raw, QgsProperty):
        return None
    try:
        value = float(raw)
    except (TypeError, ValueError):
        value = math.nan
    if not math.isfinite(value):
        return tr('{label} ({name}) must be a number; it is "{value}". Type digits, with a point for '
                  'decimals.').format(label=param.description(), name=param.name(), value=raw)
    if value < param.minimum():
        return tr("{label} ({name}) must be at least {limit:g}; it is {value:g}.").format(
            label=param.description(), name=param.name(), limit=param.minimum(), value=value)
    if value > param.maximum():
        return tr("{label} ({name}) must be at most {limit:g}; it is {value:g}.").format(
            label=param.description(), name=param.name(), limit=param.maximum(), value=value)
    return None


def destination_file(value) -> str | None:
    """The file a destination value writes, normalised (absolute, symlinks resolved, case as the file
    system compares it); None for a temporary or memory output, a database or a data-defined one."""
    path = raw_destination(value)
    if path is None:
        return None
    return os.path.normcase(os.path.realpath(os.path.abspath(os.path.expanduser(path))))


def shared_output_refusal(destinations, parameters) -> str | None:
    """A message naming two destination parameters given the same file, or None."""
    seen: dict[str, object] = {}
    for param in destinations:
        path = destination_file(parameters.get(param.name()))
        if path is None:
            continue
        first = seen.setdefault(path, param)
        if first is not param:
            return tr("{first_label} ({first}) and {second_label} ({second}) are both set to {path}; one "
                      "would overwrite the other. Give each output its own file name.").format(
                first_label=first.description(), first=first.name(), second_label=param.description(),
                second=param.name(), path=path)
    return None


class FeedbackProgress:
    """The core's :class:`~..core.progress.Progress` on top of a ``QgsProcessingFeedback``."""

    def __init__(self, feedback, start: float = 0.0, end: float = 100.0):
        self.feedback = feedback
        self.start = start
        self.end = end
        self._last_message = ""

    def is_canceled(self) -> bool:
        return bool(self.feedback is not None and self.feedback.isCanceled())

    def report(self, fraction: float, message: str = "") -> None:
        if self.feedback is None:
            return
        fraction = min(1.0, max(0.0, fraction))
        self.feedback.setProgress(self.start + (self.end - self.start) * fraction)
        if message and message != self._last_message:
            self._last_message = message
            self.feedback.pushInfo(message)


class UavAlgorithm(QgsProcessingAlgorithm):
    algorithm_id = ""
    title = ""
    summary = ""
    """What the algorithm does, for the people who fly and use the survey (tr_noop)."""
    method = ""
    """The help's last paragraph (tr_noop): how it is done, in the paper's notation (eqs., t_s, O, L_k)."""
    group_id = "missionplanning"
    """A key of GROUPS."""
    keywords: ClassVar[tuple[str, ...]] = ()
    """Search tags of this algorithm besides COMMON_TAGS."""
    requirements = GEOMETRY
    styles: ClassVar[dict[str, str]] = {}
    """Output parameter name → style name in resources/styles (without .qml)."""

    def __init__(self):
        super().__init__()
        self._styled_outputs: dict[str, str] = {}

    def name(self):
        return self.algorithm_id

    def displayName(self):
        return tr(self.title)

    def createInstance(self):
        return type(self)()

    def icon(self):
        return QIcon(ICON_PATH)

    def group(self):
        return tr(GROUPS[self.group_id])

    def groupId(self):
        return self.group_id

    def tags(self):
        """The tags in the user's language, then the English ones a translation replaced, so that a search
        finds an algorithm by either (the toolbox searches tags)."""
        english = COMMON_TAGS + self.keywords
        shown = [tr(tag) for tag in english]
        return shown + [tag for tag in english if tag not in shown]

    def shortHelpString(self):
        """The summary and the Method paragraph. Parameters are not repeated here: each explains itself in
        its own help, which the dialog shows as its tooltip and ``qgis_process help`` prints under it."""
        paragraphs = [tr(self.summary)]
        refusal = self.refusal()
        if refusal:
            paragraphs.append(f"<b>{refusal}</b>")
        if self.method:
            paragraphs.append(f"<b>{tr('Method')}</b>: {tr(self.method)}")
        return "<br><br>".join(paragraphs)

    def refusal(self) -> str | None:
        """Why this algorithm cannot run in this QGIS (a missing package, or shapely on another GEOS),
        or None."""
        return refusal_message(self.requirements, Qgis.geosVersion())

    def canExecute(self):
        refusal = self.refusal()
        return (False, refusal) if refusal else (True, "")

    def checkParameterValues(self, parameters, context):
        """Out-of-range numbers, text in a number, unknown options and two outputs on one file get a
        message naming the parameter and what it takes."""
        for param in self.parameterDefinitions():
            if isinstance(param, NamedEnumParameter) and param.name() in parameters:
                refusal = param.refusal(parameters[param.name()])
                if refusal:
                    return False, refusal
            if isinstance(param, QgsProcessingParameterNumber):
                refusal = number_refusal(param, parameters.get(param.name()))
                if refusal:
                    return False, refusal
        refusal = shared_output_refusal(self.destinationParameterDefinitions(), parameters)
        if refusal:
            return False, refusal
        return super().checkParameterValues(parameters, context)

    def add(self, param, help_text: str, advanced: bool = False):
        """Add ``param`` with its help text (its tooltip in the dialog, printed by ``qgis_process help``):
        what it does for the flight, its unit, a typical value; no paper notation (that is ``method``)."""
        if isinstance(param, NamedEnumParameter):
            help_text = f"{help_text} {param.names_help()}"
        param.setHelp(help_text)
        if advanced:
            param.setFlags(param.flags() | FLAG_ADVANCED)
        self.addParameter(param)
        return param

    def processAlgorithm(self, parameters, context, feedback):
        refusal = self.refusal()
        if refusal:
            raise QgsProcessingException(refusal)
        staged = StagedOutputs(self.destinationParameterDefinitions(), parameters)
        try:
            results = staged.commit(self.execute(staged.parameters, context, feedback), context)
        except SolveCancelled:
            raise QgsProcessingException(tr("Canceled by user.")) from None
        except PlanningError as error:
            raise QgsProcessingException(user_message(error)) from None
        finally:
            staged.discard()
        self._styled_outputs = {results[key]: name for key, name in self.styles.items() if results.get(key)}
        attach_post_processors(context, self._styled_outputs)
        return {name: python_value(value) for name, value in results.items()}

    def postProcessAlgorithm(self, context, feedback):
        embed_default_styles(context, self._styled_outputs, feedback)
        return {}

    def execute(self, parameters, context, feedback) -> dict:
        raise NotImplementedError
