"""QGIS 4 (Qt 6) readiness, checked statically: no Qt5-only idiom in the plugin's Python.

QGIS 4 runs on Qt 6 and PyQt6, where enums are scoped Python enums, ``QVariant`` no longer names field
types, ``exec_``, ``QRegExp`` and ``QDesktopWidget`` are gone and ``QAction`` lives in ``QtGui``. The
plugin also runs on QGIS 3.22 (PyQt5), where many of the new names do not exist yet, so
``plugin/processing/compat.py`` resolves each such name "new name first, 3.22 name as fallback".

The rule therefore is: **outside compat.py** no rule below may fire; **inside compat.py** an old name may
appear only as a fallback getter of ``_first(lambda: <new>, lambda: <old>)`` (the same member under
its old spelling) or in the ``else`` of the field-type version branch
(``if Qgis.QGIS_VERSION_INT >= 33800: X = QMetaType.Type.… else: X = QVariant.…``). The checker
verifies those two shapes; it does not skip the file.

Written after the rules of QGIS's own migration script (qgis/QGIS ``scripts/pyqt5_to_pyqt6/
pyqt5_to_pyqt6.py``) and the QGIS 4 plugin migration notes, as a checker of our own: pure ``ast``, no
QGIS, no PyQt. Without QGIS to introspect, an unscoped enum is recognised by its shape: a terminal
``Owner.Member`` (not called, not followed by ``.x``) where ``Owner`` is ``Qt``, ``Qgis`` or a
``Q…``/``Qgs…`` class and ``Member`` is CamelCase (SCREAMING_SNAKE constants such as
``QgsProcessing.TEMPORARY_OUTPUT`` are not enums). A bare enum *type* used as a value
(``isinstance(x, Qt.AlignmentFlag)``) reads the same way and would be flagged; the plugin has none.

Every rule is shown to fire on a snippet (``VIOLATIONS``), and the accepted spellings are shown not to
(``ACCEPTED``), so no rule is dead and none is over-eager.
"""
from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
COMPAT = "plugin/processing/compat.py"


@dataclass(frozen=True)
class Rule:
    pattern: str
    why: str
    instead: str


# Rule id -> (pattern, why it breaks on Qt 6 / QGIS 4, what to write instead).
RULES: dict[str, Rule] = {
    "direct-binding-import": Rule(
        "import PyQt5 / from PyQt5.QtCore import ... (also PyQt6, PySide*, a bare `import sip`)",
        "QGIS 4 ships PyQt6, not PyQt5; a hard-coded binding (or top-level sip, PyQt6.sip there) fails "
        "to import on one of the two QGIS majors",
        "from qgis.PyQt.QtCore import ... / from qgis.PyQt import sip (QGIS picks the binding)"),
    "qgis-pyqt-qt-module": Rule(
        "from qgis.PyQt.Qt import ... / from qgis.PyQt import Qt (the module)",
        "the catch-all PyQt5 module `Qt` does not exist in PyQt6",
        "import from the real module: from qgis.PyQt.QtCore import Qt"),
    "exec-underscore": Rule(
        "obj.exec_() / def exec_(...)",
        "PyQt6 drops the Python-2-era `exec_` alias; only `exec` exists",
        "obj.exec() (available on PyQt5 too)"),
    "qregexp": Rule(
        "QRegExp / QRegExpValidator",
        "QRegExp was removed from Qt 6 (moved to the Qt5Compat module, which PyQt6 does not wrap)",
        "QRegularExpression / QRegularExpressionValidator (both in Qt 5 as well)"),
    "qdesktopwidget": Rule(
        "QDesktopWidget / QApplication.desktop()",
        "QDesktopWidget and QApplication.desktop() were removed from Qt 6",
        "QGuiApplication.primaryScreen() / widget.screen() (QScreen API)"),
    "qapp-global": Rule(
        "qApp",
        "the `qApp` module global is not provided by PyQt6",
        "QApplication.instance() / QCoreApplication.instance()"),
    "qaction-from-qtwidgets": Rule(
        "QAction, QActionGroup, QShortcut, QUndoCommand, QUndoGroup, QUndoStack, QFileSystemModel "
        "from QtWidgets",
        "Qt 6 moved these classes from QtWidgets to QtGui",
        "qgis.PyQt.QtGui.QAction on QGIS 4; for 3.22 too, resolve it in compat.py: "
        "_first(lambda: QtGui.QAction, lambda: QtWidgets.QAction)"),
    "qvariant-type": Rule(
        "QVariant.Int, QVariant.Double, QVariant.String, QVariant.Type.X ...",
        "PyQt6 has no QVariant.Type: QGIS 4 re-adds the names only as aliases of QMetaType.Type, and "
        "QgsField's QVariant.Type signature is deprecated since 3.38",
        "a compat constant (FIELD_INT, ...) from compat.py's version branch; QMetaType.Type.Int, "
        "QMetaType.Type.QString ..."),
    "qvariant-null": Rule(
        "QVariant() / QVariant(QVariant.Int) as a NULL value",
        "PyQt6 cannot build a null QVariant: it always converts to None",
        "NULL from qgis.core (or None)"),
    "qdatetime-constructor": Rule(
        "QDateTime(y, m, d, h, min, s[, ms, spec]) / QDateTime(QDate(...))",
        "PyQt6 has neither the all-integer nor the date-only QDateTime constructor",
        "QDateTime(QDate(y, m, d), QTime(h, min, s[, ms])[, spec])"),
    "fontmetrics-width": Rule(
        "QFontMetrics(...).width(text) / widget.fontMetrics().width(text)",
        "QFontMetrics.width() was removed from Qt 6",
        "horizontalAdvance(text) (Qt >= 5.11) or boundingRect(text).width()"),
    "signal-overload-str": Rule(
        "combo.activated[str] / .highlighted[str] / .currentIndexChanged[str]",
        "Qt 6 removed the QString overloads of these QComboBox signals",
        "textActivated / textHighlighted / currentTextChanged (Qt >= 5.14), or the int signal"),
    "compiled-resources": Rule(
        "import resources_rc / from . import resources_rc (pyrcc5 output)",
        "PyQt6 has no resource compiler (pyrcc) nor the Qt resource system binding it relies on",
        "load icons and .ui files by file path (os.path.join(plugin_dir, ...))"),
    "addaction-overload": Rule(
        "menu.addAction(icon, text, receiver, member/shortcut ...) with 4 or more arguments",
        "the long QMenu/QToolBar.addAction overloads changed in Qt 6 and no longer line up",
        "action = QAction(icon, text, parent); action.triggered.connect(...); menu.addAction(action)"),
    "renamed-enum-member": Rule(
        "Qt.MidButton, Qt.TextColorRole, Qt.BackgroundColorRole, QPainter.HighQualityAntialiasing",
        "members deprecated in Qt 5 and removed in Qt 6 (scoping them is not enough)",
        "Qt.MouseButton.MiddleButton, Qt.ItemDataRole.ForegroundRole, Qt.ItemDataRole.BackgroundRole, "
        "QPainter.RenderHint.Antialiasing"),
    "qgis-enum-moved": Rule(
        "QgsWkbTypes.Point, QgsProcessing.TypeVectorLine, QgsProcessingParameterNumber.Double, "
        "QgsProcessingParameterDefinition.FlagAdvanced, QgsProcessingAlgorithm.FlagNoThreading, "
        "QgsUnitTypes.DistanceMeters ... (scoped or not)",
        "QGIS 3.30-3.36 moved these class enums into the Qgis namespace as scoped enums; QGIS 4 "
        "exposes the old spellings as deprecated aliases at best",
        "the Qgis enum (Qgis.WkbType.Point, Qgis.ProcessingSourceType.VectorLine, "
        "Qgis.ProcessingNumberParameterType.Double, Qgis.ProcessingParameterFlag.Advanced ...) through "
        "a compat.py constant while 3.22 is supported"),
    "unscoped-enum": Rule(
        "Qt.AlignLeft, QDialog.Accepted, QMessageBox.Yes, QgsFeatureSink.FastInsert, Qgis.Info ...",
        "PyQt6 enums are scoped: a Qt member is reachable only through its enum type (QGIS re-adds some "
        "of its own old spellings, as deprecated aliases only)",
        "Owner.EnumType.Member: Qt.AlignmentFlag.AlignLeft, QDialog.DialogCode.Accepted, "
        "QgsFeatureSink.Flag.FastInsert, Qgis.MessageLevel.Info (via compat.py where 3.22 lacks it)"),
    "compat-shape": Rule(
        "an old name in compat.py outside the two accepted shapes",
        "compat.py may only keep a 3.22 name as the fallback of the new one; anything else is an "
        "old idiom that QGIS 4 may not resolve",
        "_first(lambda: <new>, lambda: <old spelling of the same member>), or the field-type branch "
        "if Qgis.QGIS_VERSION_INT >= 33800: X = QMetaType.Type.T  else: X = QVariant.T"),
}

BINDINGS = frozenset({"PyQt4", "PyQt5", "PyQt6", "PySide2", "PySide6", "sip"})
QREGEXP = frozenset({"QRegExp", "QRegExpValidator"})
MOVED_TO_QTGUI = frozenset({"QAction", "QActionGroup", "QShortcut", "QUndoCommand", "QUndoGroup",
                            "QUndoStack", "QFileSystemModel"})
RENAMED_MEMBERS = {
    ("Qt", "MidButton"): "Qt.MouseButton.MiddleButton",
    ("Qt", "TextColorRole"): "Qt.ItemDataRole.ForegroundRole",
    ("Qt", "BackgroundColorRole"): "Qt.ItemDataRole.BackgroundRole",
    ("QPainter", "HighQualityAntialiasing"): "QPainter.RenderHint.Antialiasing",
}
# Classes whose enums moved into Qgis (QGIS 3.30 to 3.36): any enum access through them is old.
QGIS_ENUM_MOVED = {
    "QgsWkbTypes": "Qgis.WkbType / Qgis.GeometryType",
    "QgsProcessing": "Qgis.ProcessingSourceType",
    "QgsProcessingParameterNumber": "Qgis.ProcessingNumberParameterType",
    "QgsProcessingParameterDefinition": "Qgis.ProcessingParameterFlag",
    "QgsProcessingAlgorithm": "Qgis.ProcessingAlgorithmFlag",
    "QgsProcessingProvider": "Qgis.ProcessingProviderFlag",
    "QgsProcessingParameterField": "Qgis.ProcessingFieldParameterDataType",
    "QgsProcessingParameterFile": "Qgis.ProcessingFileParameterBehavior",
    "QgsProcessingFeatureSource": "Qgis.ProcessingFeatureSourceFlag",
    "QgsFeatureRequest": "Qgis.FeatureRequestFlag",
    "QgsUnitTypes": "Qgis.DistanceUnit / Qgis.AreaUnit / Qgis.RenderUnit ...",
    "QgsMapLayerType": "Qgis.LayerType",
}
# QVariant field-type names whose QMetaType.Type member is spelt differently (the rest are equal).
QMETATYPE_NAME = {"String": "QString", "StringList": "QStringList", "Date": "QDate", "Time": "QTime",
                  "DateTime": "QDateTime", "ByteArray": "QByteArray", "Map": "QVariantMap",
                  "List": "QVariantList", "Invalid": "UnknownType"}
FIELD_TYPES_FROM = 33800  # QgsField takes a QMetaType.Type from QGIS 3.38
# Prefixes QGIS dropped from member names when it moved an enum into Qgis.
DROPPED_PREFIXES = ("Type", "Flag", "Distance", "Area", "Volume", "Angle", "Temporal", "Render")
OVERLOADED_COMBO_SIGNALS = frozenset({"activated", "highlighted", "currentIndexChanged"})
ENUM_OWNER = re.compile(r"^(Qt|Qgis|Q[A-Z]\w*|Qgs[A-Z]\w*)$")
CAMEL_MEMBER = re.compile(r"^[A-Z]")
CONSTANT = re.compile(r"^[A-Z][A-Z0-9]*(?:_[A-Z0-9]+)+$")


@dataclass(frozen=True, order=True)
class Finding:
    path: str
    line: int
    col: int
    rule: str
    code: str

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.col}: [{self.rule}] {self.code} -> {RULES[self.rule].instead}"


def dotted(node: ast.AST) -> list[str] | None:
    """``a.b.c`` as ["a", "b", "c"]; None when the chain holds anything but names (a call, a subscript)."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name):
        return None
    parts.append(node.id)
    return parts[::-1]


def _is_font_metrics(node: ast.AST, names: set[str]) -> bool:
    if isinstance(node, ast.Name):
        return node.id in names
    if not isinstance(node, ast.Call):
        return False
    func = dotted(node.func) or [""]
    return func[-1] in ("QFontMetrics", "QFontMetricsF", "fontMetrics")


class _Visitor(ast.NodeVisitor):
    def __init__(self, source: str, path: str, parents: dict[ast.AST, ast.AST]):
        self.source, self.path, self.parents = source, path, parents
        self.findings: list[Finding] = []
        self.font_metrics: set[str] = set()

    def flag(self, node: ast.AST, rule: str, code: str | None = None) -> None:
        text = code or ast.get_source_segment(self.source, node) or ast.unparse(node)
        self.findings.append(Finding(self.path, node.lineno, node.col_offset, rule, " ".join(text.split())))

    # imports
    def visit_Import(self, node: ast.Import) -> None:
        for alias in node.names:
            self._imported_module(node, alias.name)

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        module = node.module or ""
        if node.level == 0:
            self._imported_module(node, module)
        for alias in node.names:
            self._imported_name(node, module, alias.name)

    def _imported_module(self, node: ast.stmt, module: str) -> None:
        if module.split(".")[0] in BINDINGS:
            self.flag(node, "direct-binding-import")
        if module == "qgis.PyQt.Qt":
            self.flag(node, "qgis-pyqt-qt-module")
        if module.split(".")[-1].endswith("_rc"):
            self.flag(node, "compiled-resources")

    def _imported_name(self, node: ast.ImportFrom, module: str, name: str) -> None:
        rule = {"QDesktopWidget": "qdesktopwidget", "qApp": "qapp-global"}.get(name)
        if name in QREGEXP:
            rule = "qregexp"
        elif module == "qgis.PyQt" and name == "Qt":
            rule = "qgis-pyqt-qt-module"
        elif module.split(".")[-1] == "QtWidgets" and name in MOVED_TO_QTGUI:
            rule = "qaction-from-qtwidgets"
        elif name.endswith("_rc"):
            rule = "compiled-resources"
        if rule:
            self.flag(node, rule, f"from {'.' * node.level}{module} import {name}")

    # names, attributes, definitions
    def visit_Name(self, node: ast.Name) -> None:
        self._removed_class(node, node.id)

    def _removed_class(self, node: ast.AST, name: str) -> None:
        if name in QREGEXP:
            self.flag(node, "qregexp")
        elif name == "QDesktopWidget":
            self.flag(node, "qdesktopwidget")
        elif name == "qApp":
            self.flag(node, "qapp-global")

    def visit_FunctionDef(self, node: ast.FunctionDef) -> None:
        if node.name == "exec_":
            self.flag(node, "exec-underscore", f"def {node.name}(...)")
        self.generic_visit(node)

    def visit_Attribute(self, node: ast.Attribute) -> None:
        self.generic_visit(node)
        self._removed_class(node, node.attr)
        owner = (dotted(node.value) or [""])[-1]
        if node.attr == "exec_":
            self.flag(node, "exec-underscore")
        elif node.attr in MOVED_TO_QTGUI and owner == "QtWidgets":
            self.flag(node, "qaction-from-qtwidgets")
        elif owner == "QVariant" and CAMEL_MEMBER.match(node.attr):
            self.flag(node, "qvariant-type")
        elif not CAMEL_MEMBER.match(node.attr) or CONSTANT.match(node.attr) or self._is_called(node):
            return
        elif self._renamed(node):
            self.flag(node, "renamed-enum-member", f"{ast.unparse(node)} (now {self._renamed(node)})")
        elif owner in QGIS_ENUM_MOVED:
            outer = self._outermost(node)
            self.flag(outer, "qgis-enum-moved", f"{ast.unparse(outer)} (now {QGIS_ENUM_MOVED[owner]})")
        elif ENUM_OWNER.match(owner) and self._is_terminal(node):
            self.flag(node, "unscoped-enum")

    @staticmethod
    def _renamed(node: ast.Attribute) -> str | None:
        """The Qt 6 name of a member Qt 6 removed (``Qt.MidButton``, ``Qt.MouseButton.MidButton``)."""
        for name in dotted(node) or []:
            if (name, node.attr) in RENAMED_MEMBERS:
                return RENAMED_MEMBERS[name, node.attr]
        return None

    def _is_called(self, node: ast.AST) -> bool:
        parent = self.parents.get(node)
        return isinstance(parent, ast.Call) and parent.func is node

    def _is_terminal(self, node: ast.AST) -> bool:
        parent = self.parents.get(node)
        return not (isinstance(parent, ast.Attribute) and parent.value is node)

    def _outermost(self, node: ast.AST) -> ast.AST:
        while not self._is_terminal(node):
            node = self.parents[node]
        return node

    # calls, subscripts, assignments
    def visit_Call(self, node: ast.Call) -> None:
        self.generic_visit(node)
        func = dotted(node.func) or [""]
        name, args = func[-1], node.args
        if name == "QVariant" and (not args or (len(args) == 1
                                                and (dotted(args[0]) or [""])[0] == "QVariant")):
            self.flag(node, "qvariant-null")
        elif name == "QDateTime" and (len(args) >= 6 or (
                len(args) == 1 and isinstance(args[0], ast.Call)
                and (dotted(args[0].func) or [""])[-1] == "QDate")):
            self.flag(node, "qdatetime-constructor")
        elif (isinstance(node.func, ast.Attribute) and node.func.attr == "width"
              and _is_font_metrics(node.func.value, self.font_metrics)):
            self.flag(node, "fontmetrics-width")
        elif isinstance(node.func, ast.Attribute) and node.func.attr == "addAction" and len(args) >= 4:
            self.flag(node, "addaction-overload")
        elif (isinstance(node.func, ast.Attribute) and node.func.attr == "desktop"
              and not args and not node.keywords):
            self.flag(node, "qdesktopwidget")

    def visit_Subscript(self, node: ast.Subscript) -> None:
        self.generic_visit(node)
        index = node.slice
        if (isinstance(node.value, ast.Attribute) and node.value.attr in OVERLOADED_COMBO_SIGNALS
                and ((isinstance(index, ast.Name) and index.id == "str")
                     or (isinstance(index, ast.Constant) and index.value == "QString"))):
            self.flag(node, "signal-overload-str")

    def visit_Assign(self, node: ast.Assign) -> None:
        if _is_font_metrics(node.value, set()):
            self.font_metrics.update(t.id for t in node.targets if isinstance(t, ast.Name))
        self.generic_visit(node)


# compat.py: the two shapes in which an old name is the fallback of the new one.
Span = tuple[int, int, int, int]


def _span(node: ast.AST) -> Span:
    return node.lineno, node.col_offset, node.end_lineno, node.end_col_offset


def _inside(finding: Finding, span: Span) -> bool:
    return span[:2] <= (finding.line, finding.col) < span[2:]


def _first_pair_problem(call: ast.Call) -> str | None:
    """Why ``_first(...)`` is not ``_first(lambda: <new>, lambda: <old>, ...)`` of one member, or None."""
    getters = call.args
    if call.keywords or len(getters) < 2 or not all(isinstance(g, ast.Lambda) for g in getters):
        return "_first takes two or more argument-free lambdas: the new name first, then the fallbacks"
    if any(g.args.args or g.args.posonlyargs or g.args.kwonlyargs or g.args.vararg or g.args.kwarg
           for g in getters):
        return "the getters of _first take no arguments"
    chains = [dotted(g.body) for g in getters]
    if not all(chain and len(chain) >= 2 for chain in chains):
        return "each getter of _first must be a plain dotted name (Owner.Enum.Member)"
    new = chains[0][-1]
    for old in chains[1:]:
        if old[-1] not in _old_spellings(new):
            return f"fallback {'.'.join(old)} is not the old spelling of {'.'.join(chains[0])}"
    return None


def _old_spellings(member: str) -> set[str]:
    """The names a member had before its enum moved: the same, or with the prefix (suffix) QGIS dropped
    (TypeVectorLine -> VectorLine, FlagAdvanced -> Advanced, DistanceMeters -> Meters, VectorLayer ->
    Vector, QgsWkbTypes.PointGeometry -> Qgis.GeometryType.Point). Exact, so LineStringZ is no fallback of
    LineString."""
    return {member, f"{member}Layer", f"{member}Geometry", *(prefix + member for prefix in DROPPED_PREFIXES)}


def _version_branch_problem(branch: ast.If) -> str | None:
    """Why ``if Qgis.QGIS_VERSION_INT >= N: X = QMetaType.Type.T ... else: X = QVariant.T ...`` is not
    the field-type branch compat.py may hold, or None."""
    test = branch.test
    if not (isinstance(test, ast.Compare) and dotted(test.left) == ["Qgis", "QGIS_VERSION_INT"]
            and len(test.ops) == 1 and isinstance(test.ops[0], ast.GtE)
            and isinstance(test.comparators[0], ast.Constant)
            and isinstance(test.comparators[0].value, int)
            and test.comparators[0].value >= FIELD_TYPES_FROM):
        return f"the field-type branch tests Qgis.QGIS_VERSION_INT >= {FIELD_TYPES_FROM} (or later)"
    new = _branch_assignments(branch.body, "QMetaType", ["QMetaType", "Type"])
    old = _branch_assignments(branch.orelse, "QVariant", ["QVariant"])
    if new is None or old is None:
        return ("the branch holds only `from qgis.PyQt.QtCore import QMetaType|QVariant` and "
                "NAME = QMetaType.Type.T / NAME = QVariant.T assignments")
    if [target for target, _ in new] != [target for target, _ in old]:
        return "both sides of the field-type branch assign the same names in the same order"
    for (target, meta), (_, variant) in zip(new, old):
        if meta != QMETATYPE_NAME.get(variant, variant):
            return f"{target}: QVariant.{variant} is not the fallback of QMetaType.Type.{meta}"
    return None


def _branch_assignments(body: list[ast.stmt], imported: str, prefix: list[str]):
    """[(target, member)] of ``NAME = <prefix>.member`` lines, or None when the body holds anything else."""
    pairs = []
    for stmt in body:
        if (isinstance(stmt, ast.ImportFrom) and stmt.module == "qgis.PyQt.QtCore"
                and [a.name for a in stmt.names] == [imported]):
            continue
        chain = dotted(stmt.value) if isinstance(stmt, ast.Assign) else None
        if (not chain or chain[:-1] != prefix or len(stmt.targets) != 1
                or not isinstance(stmt.targets[0], ast.Name)):
            return None
        pairs.append((stmt.targets[0].id, chain[-1]))
    return pairs


def _compat_fallbacks(tree: ast.Module) -> list[tuple[ast.AST, list[Span], str | None]]:
    """(construct, spans whose findings it may excuse, shape problem or None) for each fallback
    construct of compat.py: every ``_first(...)`` call and every module-level version branch."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "_first":
            found.append((node, [_span(g) for g in node.args[1:]], _first_pair_problem(node)))
    for node in tree.body:
        if isinstance(node, ast.If) and "QGIS_VERSION_INT" in ast.unparse(node.test):
            found.append((node, [_span(s) for s in node.orelse], _version_branch_problem(node)))
    return found


def _excuse_fallbacks(tree: ast.Module, path: str, findings: list[Finding]):
    """compat.py: (findings left, findings excused as verified fallbacks of the new name)."""
    excused: list[Finding] = []
    for node, spans, problem in _compat_fallbacks(tree):
        # a shape finding of a nested construct is never excused by the construct around it
        inside = [f for f in findings if f.rule != "compat-shape" and _inside(f, _span(node))]
        if not inside:
            continue
        fallback = [f for f in inside if any(_inside(f, span) for span in spans)]
        if not problem and len(fallback) < len(inside):
            problem = "an old name where the new one belongs (first getter of _first, `if` side of a branch)"
        if problem:
            findings.append(Finding(path, node.lineno, node.col_offset, "compat-shape", problem))
        else:
            excused += fallback
            findings = [f for f in findings if f not in fallback]
    return sorted(findings), sorted(excused)


def check_source(source: str, path: str = "<snippet>", compat: bool = False):
    """(findings, excused): what breaks on Qt 6, and, in compat mode, the verified 3.22 fallbacks."""
    tree = ast.parse(source, filename=path)
    parents = {child: parent for parent in ast.walk(tree) for child in ast.iter_child_nodes(parent)}
    visitor = _Visitor(source, path, parents)
    visitor.visit(tree)
    findings = sorted(set(visitor.findings))
    return _excuse_fallbacks(tree, path, findings) if compat else (findings, [])


def rules_fired(source: str, compat: bool = False) -> set[str]:
    return {finding.rule for finding in check_source(source, compat=compat)[0]}


def plugin_sources() -> list[Path]:
    return [REPO / "__init__.py", *sorted((REPO / "plugin").rglob("*.py"))]


def check_plugin() -> tuple[list[Finding], list[Finding]]:
    findings, excused = [], []
    for path in plugin_sources():
        relative = path.relative_to(REPO).as_posix()
        found, ok = check_source(path.read_text(encoding="utf-8"), relative, compat=relative == COMPAT)
        findings += found
        excused += ok
    return findings, excused


# Each rule fires on each of its snippets (the test also demands a snippet for every rule).
VIOLATIONS: dict[str, tuple[str, ...]] = {
    "direct-binding-import": ("from PyQt5.QtCore import Qt", "import PyQt5.QtWidgets", "import sip",
                              "from PyQt6 import QtGui"),
    "qgis-pyqt-qt-module": ("from qgis.PyQt.Qt import Qt", "from qgis.PyQt import Qt", "import qgis.PyQt.Qt"),
    "exec-underscore": ("dialog.exec_()", "menu.exec_(point)", "run = dialog.exec_",
                        "class D(QDialog):\n    def exec_(self):\n        pass"),
    "qregexp": ("from qgis.PyQt.QtCore import QRegExp", "pattern = QRegExp('[0-9]+')",
                "v = QtGui.QRegExpValidator(pattern)"),
    "qdesktopwidget": ("from qgis.PyQt.QtWidgets import QDesktopWidget", "size = QDesktopWidget().size()",
                       "geometry = QApplication.desktop().screenGeometry()"),
    "qapp-global": ("from qgis.PyQt.QtWidgets import qApp", "qApp.processEvents()"),
    "qaction-from-qtwidgets": ("from qgis.PyQt.QtWidgets import QAction",
                               "from qgis.PyQt.QtWidgets import QDialog, QShortcut",
                               "action = QtWidgets.QAction('Run', parent)"),
    "qvariant-type": ("field = QgsField('n', QVariant.Int)", "kind = QVariant.String",
                      "kind = QVariant.Type.Double"),
    "qvariant-null": ("feature['x'] = QVariant()", "value = QVariant(QVariant.Int)"),
    "qdatetime-constructor": ("t = QDateTime(2024, 1, 2, 3, 4, 5)",
                              "t = QDateTime(2024, 1, 2, 3, 4, 5, 0, Qt.TimeSpec.UTC)",
                              "t = QDateTime(QDate(2024, 1, 2))"),
    "fontmetrics-width": ("w = self.fontMetrics().width('text')", "w = QFontMetrics(font).width('text')",
                          "metrics = QFontMetricsF(font)\nw = metrics.width('text')"),
    "signal-overload-str": ("combo.activated[str].connect(slot)",
                            "combo.currentIndexChanged['QString'].connect(slot)"),
    "compiled-resources": ("from . import resources_rc", "import resources_rc", "from .gui import icons_rc"),
    "addaction-overload": ("menu.addAction(icon, 'Run', self.run, 'Ctrl+R')",),
    "renamed-enum-member": ("button = Qt.MidButton", "role = Qt.TextColorRole",
                            "role = Qt.ItemDataRole.BackgroundColorRole",
                            "painter.setRenderHint(QPainter.HighQualityAntialiasing)"),
    "qgis-enum-moved": ("kind = QgsWkbTypes.Point", "kind = QgsWkbTypes.Type.LineStringZ",
                        "QgsProcessingParameterFeatureSource('IN', 'In', [QgsProcessing.TypeVectorPolygon])",
                        "QgsProcessingParameterNumber('N', 'N', QgsProcessingParameterNumber.Double)",
                        "p.setFlags(p.flags() | QgsProcessingParameterDefinition.FlagAdvanced)",
                        "flags = QgsProcessingAlgorithm.FlagNoThreading",
                        "unit = QgsUnitTypes.DistanceMeters",
                        "is_vector = kind == QgsMapLayerType.VectorLayer",
                        "request = QgsFeatureRequest().setFlags(QgsFeatureRequest.NoGeometry)"),
    "unscoped-enum": ("label.setAlignment(Qt.AlignLeft | Qt.AlignTop)", "ok = result == QDialog.Accepted",
                      "buttons = QMessageBox.Yes", "sink.addFeature(f, QgsFeatureSink.FastInsert)",
                      "feedback.pushMessage('x', Qgis.Info)", "kind = QtCore.Qt.Checked",
                      "zone = Qt.UTC", "policy = QSizePolicy.Expanding"),
}

# In compat mode: an old name outside the two accepted shapes is reported as compat-shape.
COMPAT_SHAPE_VIOLATIONS = (
    # the fallback is another member, not the old spelling of the new one
    "A = _first(lambda: Qgis.WkbType.LineString, lambda: QgsWkbTypes.PointZ)",
    "A = _first(lambda: Qgis.WkbType.LineString, lambda: QgsWkbTypes.LineStringZ)",
    # the old name first: the new one would never be tried
    "A = _first(lambda: QgsWkbTypes.Point, lambda: Qgis.WkbType.Point)",
    # no new name at all
    "A = _first(lambda: QgsWkbTypes.Point)",
    # not a plain name in the fallback
    "A = _first(lambda: Qgis.WkbType.Point, lambda: getattr(QgsWkbTypes, 'Point') or QgsWkbTypes.Point)",
    # the version branch on the wrong version, on mismatched members, or with other code in it
    "if Qgis.QGIS_VERSION_INT >= 32200:\n    F = QMetaType.Type.Int\nelse:\n    F = QVariant.Int",
    "if Qgis.QGIS_VERSION_INT >= 33800:\n    F = QMetaType.Type.QString\nelse:\n    F = QVariant.Int",
    "if Qgis.QGIS_VERSION_INT >= 33800:\n    F = QMetaType.Type.Int\nelse:\n    F = QVariant.Int\n    G = 1",
    "if Qgis.QGIS_VERSION_INT >= 33800:\n    F = QMetaType.Type.Int\nelse:\n    G = QVariant.Int",
    # the old name on the new side, and a broken pair nested in an otherwise valid branch
    "if Qgis.QGIS_VERSION_INT >= 33800:\n    F = QVariant.Int\nelse:\n    F = QVariant.Int",
    "if Qgis.QGIS_VERSION_INT >= 33800:\n    F = QMetaType.Type.Int\nelse:\n"
    "    F = _first(lambda: QVariant.Int, lambda: QVariant.Double)",
)

# What the plugin writes instead: none of it may be flagged.
ACCEPTED = (
    "from qgis.PyQt.QtCore import Qt, QCoreApplication, QMetaType, QVariant, QRegularExpression",
    "from qgis.PyQt.QtGui import QAction, QIcon\nfrom qgis.PyQt import sip, QtWidgets",
    "from qgis.core import NULL, Qgis, QgsProcessing, QgsWkbTypes, QgsFeatureSink",
    "from .compat import FAST_INSERT, SOURCE_LINE\nfrom . import resources",
    "dialog.exec()\nmenu.exec(point)",
    "label.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignTop)",
    "ok = result == QDialog.DialogCode.Accepted\nb = QMessageBox.StandardButton.Yes",
    "sink.addFeature(f, QgsFeatureSink.Flag.FastInsert)\nfeedback.pushMessage('x', Qgis.MessageLevel.Info)",
    "kind = Qgis.WkbType.PointZ\nsource = Qgis.ProcessingSourceType.VectorLine",
    "flag = Qgis.ProcessingParameterFlag.Advanced\nnumber = Qgis.ProcessingNumberParameterType.Double",
    "field = QgsField('n', QMetaType.Type.Int)\ntext = QMetaType.Type.QString\nnull = NULL",
    "out = QgsProcessing.TEMPORARY_OUTPUT\nif Qgis.QGIS_VERSION_INT >= 33800:\n    pass",
    "z = QgsWkbTypes.hasZ(kind)\nname = QgsWkbTypes.displayString(kind)\nversion = Qgis.geosVersion()",
    "details = QgsProcessingContext.LayerDetails('n', project)\n"
    "request = QgsFeatureRequest().setNoAttributes()",
    "text = QCoreApplication.translate('ctx', 'x')\nicon = QIcon(path)\nsize = QSize(1, 2)",
    "button = Qt.MouseButton.MiddleButton\nrole = Qt.ItemDataRole.ForegroundRole",
    "t = QDateTime(QDate(2024, 1, 2), QTime(3, 4, 5), Qt.TimeSpec.UTC)",
    "w = self.fontMetrics().horizontalAdvance('text')\nr = QFontMetrics(font).boundingRect('t').width()",
    "combo.textActivated.connect(slot)\ncombo.activated.connect(slot)\nrow = table[str]",
    "action = QAction(icon, 'Run', parent)\naction.triggered.connect(run)\nmenu.addAction(action)",
    "screen = QGuiApplication.primaryScreen()\napp = QApplication.instance()",
    "action = QtGui.QAction('Run', parent)\nvalue = self.Accepted\n"
    "class D(QDialog):\n    def exec(self): ...",
)

# A compat.py in the two accepted shapes: clean in compat mode, flagged anywhere else.
COMPAT_ACCEPTED = """
from qgis.core import Qgis, QgsFeatureSink, QgsProcessing, QgsProcessingParameterDefinition, QgsWkbTypes
from qgis.PyQt import QtGui, QtWidgets

SOURCE_LINE = _first(lambda: Qgis.ProcessingSourceType.VectorLine, lambda: QgsProcessing.TypeVectorLine)
FLAG_ADVANCED = _first(lambda: Qgis.ProcessingParameterFlag.Advanced,
                       lambda: QgsProcessingParameterDefinition.FlagAdvanced)
WKB_POINT_Z = _first(lambda: Qgis.WkbType.PointZ, lambda: QgsWkbTypes.PointZ)
FAST_INSERT = _first(lambda: QgsFeatureSink.Flag.FastInsert, lambda: QgsFeatureSink.FastInsert)
QAction = _first(lambda: QtGui.QAction, lambda: QtWidgets.QAction)
METERS = _first(lambda: Qgis.DistanceUnit.Meters, lambda: QgsUnitTypes.DistanceMeters)
VECTOR = _first(lambda: Qgis.LayerType.Vector, lambda: QgsMapLayerType.VectorLayer)
LINE = _first(lambda: Qgis.GeometryType.Line, lambda: QgsWkbTypes.LineGeometry)

if Qgis.QGIS_VERSION_INT >= 33800:
    from qgis.PyQt.QtCore import QMetaType

    FIELD_INT = QMetaType.Type.Int
    FIELD_STRING = QMetaType.Type.QString
else:
    from qgis.PyQt.QtCore import QVariant

    FIELD_INT = QVariant.Int
    FIELD_STRING = QVariant.String
"""

def test_every_rule_is_explained_and_shown_to_fire():
    for rule_id, rule in RULES.items():
        assert rule.pattern and rule.why and rule.instead, rule_id
    assert set(VIOLATIONS) | {"compat-shape"} == set(RULES)


@pytest.mark.parametrize(("rule", "snippet"),
                         [(rule, snippet) for rule, snippets in VIOLATIONS.items() for snippet in snippets])
def test_rule_fires(rule, snippet):
    assert rule in rules_fired(snippet), check_source(snippet)[0]
    # and fires the same way inside compat.py, where nothing excuses a bare old name
    assert rule in rules_fired(snippet, compat=True)


@pytest.mark.parametrize("snippet", ACCEPTED)
def test_accepted_form_is_not_flagged(snippet):
    assert check_source(snippet)[0] == []


def test_compat_fallbacks_in_the_accepted_shapes_pass_only_in_compat():
    findings, excused = check_source(COMPAT_ACCEPTED, compat=True)
    assert findings == []
    assert {f.rule for f in excused} == {"qgis-enum-moved", "unscoped-enum", "qaction-from-qtwidgets",
                                         "qvariant-type"}
    outside = {f.rule for f in check_source(COMPAT_ACCEPTED)[0]}
    assert outside == {f.rule for f in excused}


@pytest.mark.parametrize("snippet", COMPAT_SHAPE_VIOLATIONS)
def test_compat_old_name_outside_the_accepted_shapes_is_flagged(snippet):
    fired = rules_fired(snippet, compat=True)
    assert "compat-shape" in fired
    assert fired & {"qgis-enum-moved", "qvariant-type"}, "the old name itself stays reported"


def test_scan_covers_every_plugin_module():
    scanned = {path.relative_to(REPO).as_posix() for path in plugin_sources()}
    assert {"__init__.py", "plugin/plugin.py", COMPAT, "plugin/processing/provider.py"} <= scanned
    assert all(name == "__init__.py" or name.startswith("plugin/") for name in scanned)


def test_plugin_has_no_qt5_only_idioms():
    findings, _ = check_plugin()
    report = "\n".join(map(str, findings))
    assert not findings, f"Qt5-only idioms (QGIS 4 / Qt 6 will not run them):\n{report}"


def test_compat_py_is_checked_not_skipped():
    """compat.py's 3.22 names pass only because each is a verified fallback of the new one."""
    compat = (REPO / COMPAT).read_text(encoding="utf-8")
    findings, excused = check_source(compat, COMPAT, compat=True)
    assert findings == []
    assert excused, "compat.py has no 3.22 fallback left: drop this test's premise, or 3.22 support"
    assert sorted(excused) == sorted(check_source(compat, COMPAT)[0])
