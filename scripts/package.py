"""Build the installable plugin zip: the committed tree (``git archive``, honouring export-ignore)
under ``uavcoverage/``, plus the compiled translations, which are build products and not committed.

Usage: python scripts/package.py dist/uavcoverage-<version>.zip
"""

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PREFIX = "uavcoverage/"


def main(argv: list[str]) -> int:
    target = Path(argv[1])
    target.parent.mkdir(parents=True, exist_ok=True)
    target.unlink(missing_ok=True)
    subprocess.run(["git", "archive", "--format=zip", f"--prefix={PREFIX}", "-o", str(target), "HEAD"],
                   cwd=ROOT, check=True)
    compiled = sorted((ROOT / "i18n").glob("*.qm"))
    if not compiled:
        print("no compiled translations in i18n/: run `make translations` first", file=sys.stderr)
        return 1
    with zipfile.ZipFile(target, "a", compression=zipfile.ZIP_DEFLATED) as archive:
        for path in compiled:
            archive.write(path, PREFIX + path.relative_to(ROOT).as_posix())
    print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
