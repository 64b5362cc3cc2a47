"""What every algorithm of the provider shares: naming, icon, help text, dependency checks, errors.

Subclasses declare ``algorithm_id``, ``title``, ``summary`` and ``requirements``, add parameters with
:meth:`UavAlgorithm.add`, and implement :meth:`UavAlgorithm.execute`. Errors the core raises in
words (:class:`PlanningError`) reach the user as a ``QgsProcessingException`` with that text,
never as a traceback.
"""

from __future__ import annotations

import os
from typing import ClassVar

from qgis.core import Qgis, QgsProcessingAlgorithm, QgsProcessingException, QgsProcessingParameterNumber
from qgis.PyQt.QtGui import QIcon

from ..core.errors import PlanningError, SolveCancelled
from ..core.i18n import tr
from ..dependencies import GEOMETRY, refusal_message
from .compat import FLAG_ADVANCED
from .named_enum import NamedEnumParameter
from .styling import attach_post_processors, embed_default_styles

ICON_PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                         "resources", "icon.svg")


def user_message(error: PlanningError) -> str:
    """The core's message, led by the parameter it is about when the text does not already name it."""
    message = str(error)
    if error.parameter and error.parameter not in message:
        return f"{error.parameter}: {message}"
    return message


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

    def shortHelpString(self):
        lines = [tr(self.summary), ""]
        for param in self.parameterDefinitions():
            if param.help():
                lines.append(f"<b>{param.description()}</b> ({param.name()}): {param.help()}")
        refusal = self.refusal()
        if refusal:
            lines += ["", f"<b>{refusal}</b>"]
        return "<br>".join(lines)

    def refusal(self) -> str | None:
        """Why this algorithm cannot run in this QGIS (a missing package, or shapely on another GEOS),
        or None."""
        return refusal_message(self.requirements, Qgis.geosVersion())

    def canExecute(self):
        refusal = self.refusal()
        return (False, refusal) if refusal else (True, "")

    def checkParameterValues(self, parameters, context):
        """Out-of-range numbers and unknown options get a message naming the parameter and what it takes."""
        for param in self.parameterDefinitions():
            if isinstance(param, NamedEnumParameter) and param.name() in parameters:
                refusal = param.refusal(parameters[param.name()])
                if refusal:
                    return False, refusal
            if (not isinstance(param, QgsProcessingParameterNumber)
                    or parameters.get(param.name()) in (None, "")):
                continue
            try:
                value = float(parameters[param.name()])
            except (TypeError, ValueError):
                continue
            if value < param.minimum():
                return False, tr("{label} ({name}) must be at least {limit:g}; it is {value:g}.").format(
                    label=param.description(), name=param.name(), limit=param.minimum(), value=value)
            if value > param.maximum():
                return False, tr("{label} ({name}) must be at most {limit:g}; it is {value:g}.").format(
                    label=param.description(), name=param.name(), limit=param.maximum(), value=value)
        return super().checkParameterValues(parameters, context)

    def add(self, param, help_text: str, advanced: bool = False):
        """Add ``param`` with its help text (shown in the dialog and in ``qgis_process help``)."""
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
        try:
            results = self.execute(parameters, context, feedback)
        except SolveCancelled:
            raise QgsProcessingException(tr("Canceled by user.")) from None
        except PlanningError as error:
            raise QgsProcessingException(user_message(error)) from None
        self._styled_outputs = {results[key]: name for key, name in self.styles.items() if results.get(key)}
        attach_post_processors(context, self._styled_outputs)
        return results

    def postProcessAlgorithm(self, context, feedback):
        embed_default_styles(context, self._styled_outputs, feedback)
        return {}

    def execute(self, parameters, context, feedback) -> dict:
        raise NotImplementedError
