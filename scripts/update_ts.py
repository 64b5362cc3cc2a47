"""Refresh a Qt .ts file from every ``tr("…")`` and ``tr_noop("…")`` literal in the plugin.

Qt's pylupdate only knows Qt classes' ``self.tr``; the plugin translates through one function
(``plugin.core.i18n.tr``, context ``uavcoverage``), core included, so this script reads the
Python sources with ``ast`` instead. Existing translations are kept; strings no longer in the
code are dropped; new ones are added as unfinished.

Usage: python scripts/update_ts.py i18n/uavcoverage_pt_BR.ts
"""

import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONTEXT = "uavcoverage"
MARKERS = {"tr", "tr_noop"}


def source_strings(root: Path = ROOT) -> list[str]:
    """Every literal passed to tr()/tr_noop() under plugin/, in first-seen order."""
    seen: dict[str, None] = {}
    for path in sorted((root / "plugin").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
            if not isinstance(node, ast.Call) or not node.args:
                continue
            name = node.func.id if isinstance(node.func, ast.Name) else getattr(node.func, "attr", None)
            arg = node.args[0]
            if name in MARKERS and isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                seen.setdefault(arg.value, None)
    return list(seen)


def existing_translations(ts_path: Path) -> dict[str, str]:
    if not ts_path.exists():
        return {}
    done = {}
    for message in ET.parse(ts_path).getroot().iter("message"):
        source, translation = message.findtext("source"), message.find("translation")
        if source is not None and translation is not None and translation.get("type") != "unfinished":
            done[source] = translation.text or ""
    return done


def write_ts(ts_path: Path, strings: list[str], translations: dict[str, str], language: str) -> None:
    ts = ET.Element("TS", version="2.1", language=language, sourcelanguage="en")
    context = ET.SubElement(ts, "context")
    ET.SubElement(context, "name").text = CONTEXT
    for text in strings:
        message = ET.SubElement(context, "message")
        ET.SubElement(message, "source").text = text
        translation = ET.SubElement(message, "translation")
        if translations.get(text):
            translation.text = translations[text]
        else:
            translation.set("type", "unfinished")
    tree = ET.ElementTree(ts)
    ET.indent(tree)
    with open(ts_path, "wb") as handle:
        handle.write(b'<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n')
        tree.write(handle, encoding="utf-8")


def main(argv: list[str]) -> int:
    ts_path = Path(argv[1])
    language = ts_path.stem.split("_", 1)[1] if "_" in ts_path.stem else "en"
    strings = source_strings()
    translations = existing_translations(ts_path)
    write_ts(ts_path, strings, translations, language)
    missing = sum(1 for text in strings if not translations.get(text))
    print(f"{ts_path}: {len(strings)} strings, {missing} untranslated")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
