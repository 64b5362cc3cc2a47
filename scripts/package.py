"""Build the installable plugin zip: the committed tree (``git archive HEAD``, honouring export-ignore)
under ``uavcoverage/``, plus the compiled translations, which are build products and not committed.

The zip holds what is committed, never the work tree. So a tree with uncommitted changes to tracked files
is refused, naming them: the zip would silently lack them. ``--allow-dirty`` builds it anyway and says on
stderr which changes (and which untracked files) it leaves out; the qgis_process tests use it, since they
test the committed tree by design.

Usage: python scripts/package.py [--allow-dirty] dist/uavcoverage-<version>.zip
"""

from __future__ import annotations

import argparse
import subprocess  # nosec B404  # git only, fixed argument lists, no shell
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PREFIX = "uavcoverage/"


def git(root: Path, *args: str) -> str:
    return subprocess.run(["git", *args], cwd=root, check=True, capture_output=True,  # nosec B603 B607
                          text=True).stdout


def uncommitted(root: Path) -> tuple[list[str], list[str]]:
    """(changed tracked files, untracked files not ignored), as ``git status --porcelain`` lines."""
    lines = git(root, "status", "--porcelain=v1", "--untracked-files=all").splitlines()
    changed = [line for line in lines if not line.startswith("??")]
    untracked = [line for line in lines if line.startswith("??")]
    return changed, untracked


def dirty_report(root: Path, changed: list[str], untracked: list[str]) -> str:
    """What the zip leaves out, as the lines of ``git status --porcelain``."""
    head = git(root, "rev-parse", "--short", "HEAD").strip()
    lines = [f"The zip holds the last commit ({head}), not the work tree. Not in it:"]
    if changed:
        lines.append("  uncommitted changes to tracked files:")
        lines += [f"    {line}" for line in changed]
    if untracked:
        lines.append("  untracked files:")
        lines += [f"    {line}" for line in untracked]
    return "\n".join(lines)


def build(root: Path, target: Path) -> int:
    target.parent.mkdir(parents=True, exist_ok=True)
    target.unlink(missing_ok=True)
    git(root, "archive", "--format=zip", f"--prefix={PREFIX}", "-o", str(target.resolve()), "HEAD")
    compiled = sorted((root / "i18n").glob("*.qm"))
    if not compiled:
        target.unlink()
        print("no compiled translations in i18n/: run `make translations` first", file=sys.stderr)
        return 1
    with zipfile.ZipFile(target, "a", compression=zipfile.ZIP_DEFLATED) as archive:
        for path in compiled:
            archive.write(path, PREFIX + path.relative_to(root).as_posix())
    print(target)
    return 0


def main(argv: list[str], root: Path = ROOT) -> int:
    parser = argparse.ArgumentParser(prog="package.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("target", type=Path, help="the zip to write, e.g. dist/uavcoverage-0.1.0.zip")
    parser.add_argument("--allow-dirty", action="store_true",
                        help="build from HEAD even with uncommitted changes, listing what is left out")
    args = parser.parse_args(argv[1:])
    changed, untracked = uncommitted(root)
    if changed and not args.allow_dirty:
        print("package.py: refusing to build: tracked files have uncommitted changes.\n"
              + dirty_report(root, changed, untracked)
              + "\nCommit them (or stash them) first, or pass --allow-dirty to build the last commit anyway.",
              file=sys.stderr)
        return 2
    if changed:
        print("package.py: WARNING (--allow-dirty): the zip is the last commit WITHOUT your uncommitted "
              "changes.\n"
              + dirty_report(root, changed, untracked), file=sys.stderr)
    elif untracked:
        print("package.py: note: " + dirty_report(root, changed, untracked), file=sys.stderr)
    return build(root, args.target)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
