"""Write metadata.txt's ``changelog=`` from CHANGELOG.md (the QGIS plugin repository and plugin manager
show it). Standard library only: ``python3 scripts/changelog.py`` (``make changelog``) rewrites the key,
``--check`` only says whether it is up to date (exit 1 if not).

Released versions only, newest first: ``## [Unreleased]`` is left out until it gets a version. The value
is plain text for ``configparser``, as QGIS reads metadata.txt: the first line on the key's line, the
others indented by four spaces (as ``about=`` is written), no blank lines. Markdown headings become
``0.1.0 (2026-12-13)`` and ``Added:`` lines (an indented line starting with ``#`` would be read as a
comment and dropped), a list item wrapped over several lines becomes one line, and ``%`` is written
``%%`` (QGIS's parser interpolates). Only the ``changelog=`` key of metadata.txt is touched.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHANGELOG = ROOT / "CHANGELOG.md"
METADATA = ROOT / "metadata.txt"
KEY = "changelog"
INDENT = "    "

_VERSION = re.compile(r"^## \[(?P<version>[^\]]+)\](?:\s+-\s+(?P<date>\S+))?\s*$")
_SECTION = re.compile(r"^### (?P<name>.+?)\s*$")
_LINK_DEFINITION = re.compile(r"^\[[^\]]+\]:\s")


def changelog_lines(markdown: str) -> list[str]:
    """The lines of the ``changelog=`` value (unescaped, unindented) for the released versions."""
    lines: list[str] = []
    releasing = False
    for raw in markdown.splitlines():
        line = raw.rstrip()
        version = _VERSION.match(line)
        if version:
            releasing = version["version"].lower() != "unreleased"
            if releasing:
                date = version["date"]
                lines.append(f"{version['version']} ({date})" if date else version["version"])
            continue
        if line.startswith("# ") or not releasing or not line.strip() or _LINK_DEFINITION.match(line):
            continue
        section = _SECTION.match(line)
        if section:
            lines.append(f"{section['name']}:")
        elif line.startswith((" ", "\t")) and lines and lines[-1].startswith("- "):
            lines[-1] += " " + line.strip()  # a list item's wrapped continuation
        elif line.lstrip().startswith(("#", ";")):
            raise ValueError(f"CHANGELOG.md: {line!r} would be read as a comment in metadata.txt")
        else:
            lines.append(line.strip())
    if not lines:
        raise ValueError("CHANGELOG.md has no released version (## [x.y.z] - date)")
    return lines


def metadata_entry(markdown: str) -> str:
    """``changelog=…`` with its continuation lines, as metadata.txt holds it (ends with a newline)."""
    escaped = [line.replace("%", "%%") for line in changelog_lines(markdown)]
    return f"{KEY}={escaped[0]}\n" + "".join(f"{INDENT}{line}\n" for line in escaped[1:])


def _key_span(lines: list[str], key: str) -> tuple[int, int] | None:
    """Where ``key=`` and its continuation lines are in ``lines`` (start, end), or None."""
    for start, line in enumerate(lines):
        if re.match(rf"{re.escape(key)}\s*[=:]", line):
            end = start + 1
            while end < len(lines) and lines[end][:1] in (" ", "\t") and lines[end].strip():
                end += 1
            return start, end
    return None


def with_changelog(metadata: str, markdown: str) -> str:
    """``metadata`` with its ``changelog=`` replaced by (or, when absent, given after ``about=``) the entry
    CHANGELOG.md gives; every other line is kept as it is."""
    lines = metadata.splitlines(keepends=True)
    entry = metadata_entry(markdown).splitlines(keepends=True)
    span = _key_span(lines, KEY)
    if span is None:
        about = _key_span(lines, "about")
        at = about[1] if about else len(lines)
        if at == len(lines) and lines and not lines[-1].endswith("\n"):
            lines[-1] += "\n"
        span = (at, at)
    return "".join(lines[:span[0]] + entry + lines[span[1]:])


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if metadata.txt is not up to date")
    args = parser.parse_args(argv)
    current = METADATA.read_text(encoding="utf-8")
    wanted = with_changelog(current, CHANGELOG.read_text(encoding="utf-8"))
    if args.check:
        if wanted != current:
            print("metadata.txt's changelog= is not what CHANGELOG.md gives: run `make changelog`",
                  file=sys.stderr)
            return 1
        return 0
    if wanted != current:
        METADATA.write_text(wanted, encoding="utf-8")
        print(f"updated {METADATA.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
