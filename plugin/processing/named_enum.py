"""Enumeration parameters a script may set by name as well as by index (``--AREA_MODE=exact`` or ``=0``).

QGIS's enum parameter takes indices (what the dialog, the modeler and existing scripts send) or, with
``usesStaticStrings``, names, never both; and a static-string enum shows its raw names in the dialog.
:class:`NamedEnumParameter` keeps the translated labels and the indices, and also accepts each option's
stable name (the values of :mod:`..core.choices`).
"""
from __future__ import annotations

from qgis.core import QgsProcessingParameterEnum

from ..core.errors import PlanningError
from ..core.i18n import tr


class NamedEnumParameter(QgsProcessingParameterEnum):
    """An enum whose options are ``labels`` for people and ``names`` for scripts, in the same order."""

    def __init__(self, name: str, description: str, labels: list[str], names: tuple[str, ...],
                 defaultValue: int = 0):
        super().__init__(name, description, labels, defaultValue=defaultValue)
        if len(labels) != len(names):
            raise ValueError(f"{name}: {len(labels)} labels for {len(names)} names")
        self.names = tuple(names)

    def checkValueIsAcceptable(self, value, context=None):
        if isinstance(value, str) and value.strip() in self.names:
            return True
        return super().checkValueIsAcceptable(value, context)

    def clone(self):
        twin = NamedEnumParameter(self.name(), self.description(), self.options(), self.names,
                                  self.defaultValue())
        twin.setFlags(self.flags())
        twin.setHelp(self.help())
        return twin

    def name_of(self, value) -> str | None:
        """The option name that ``value`` (a name, an index, or an index as text) stands for, or None."""
        if value is None or value == "":
            value = self.defaultValue()
        if isinstance(value, str):
            text = value.strip()
            if text in self.names:
                return text
            value = int(text) if text.isdigit() else None
        if isinstance(value, int) and 0 <= value < len(self.names):
            return self.names[value]
        return None

    def refusal(self, value) -> str | None:
        """Why ``value`` is no option of this parameter, naming every option; None when it is one."""
        if self.name_of(value) is not None:
            return None
        return tr("{name} must be one of {names} (or its number, 0 to {last}); it is \"{value}\".").format(
            name=self.name(), names=", ".join(self.names), last=len(self.names) - 1, value=value)

    def names_help(self) -> str:
        """The sentence the help gains: which names a script may write."""
        return tr("Scripts may give the name instead of the number: {names}.").format(
            names=", ".join(self.names))


def enum_name(alg, parameters: dict, name: str) -> str:
    """The option name chosen for the :class:`NamedEnumParameter` ``name`` of ``alg``."""
    definition = alg.parameterDefinition(name)
    chosen = definition.name_of(parameters.get(name))
    if chosen is None:
        raise PlanningError(definition.refusal(parameters.get(name)), name)
    return chosen
