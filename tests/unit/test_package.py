"""scripts/package.py builds the zip from the last commit, so it refuses a work tree with uncommitted changes,
and with --allow-dirty says what the zip leaves out."""

import subprocess
import zipfile

import pytest
from helpers import load_script


def git(root, *args):
    subprocess.run(["git", "-c", "user.name=test", "-c", "user.email=test@example.org", *args], cwd=root,
                   check=True, capture_output=True)


@pytest.fixture()
def plugin_repo(tmp_path):
    """A committed plugin tree: metadata.txt, a module, a compiled (ignored) translation."""
    root = tmp_path / "repo"
    (root / "i18n").mkdir(parents=True)
    (root / "metadata.txt").write_text("[general]\nversion=1.0\n", encoding="utf-8")
    (root / "module.py").write_text("ANSWER = 1\n", encoding="utf-8")
    (root / ".gitignore").write_text("i18n/*.qm\n", encoding="utf-8")
    (root / "i18n" / "uavcoverage_pt_BR.qm").write_bytes(b"qm")
    git(root, "init", "-q")
    git(root, "add", ".")
    git(root, "commit", "-q", "-m", "plugin")
    return root


def build(root, tmp_path, *flags):
    target = tmp_path / "dist" / "plugin.zip"
    return load_script("package").main(["package.py", *flags, str(target)], root=root), target


def shipped(target, name):
    """The text of ``name`` in the zip, or None when the zip does not hold it."""
    with zipfile.ZipFile(target) as archive:
        path = f"uavcoverage/{name}"
        return archive.read(path).decode() if path in archive.namelist() else None


def test_a_clean_tree_is_packaged_with_its_translations(plugin_repo, tmp_path, capsys):
    status, target = build(plugin_repo, tmp_path)
    assert status == 0 and capsys.readouterr().err == ""
    assert shipped(target, "module.py") == "ANSWER = 1\n"
    assert shipped(target, "i18n/uavcoverage_pt_BR.qm") == "qm"


def test_uncommitted_changes_are_refused_naming_them(plugin_repo, tmp_path, capsys):
    (plugin_repo / "module.py").write_text("ANSWER = 2\n", encoding="utf-8")
    status, target = build(plugin_repo, tmp_path)
    err = capsys.readouterr().err
    assert status != 0 and not target.exists()
    assert "refusing" in err and "module.py" in err and "--allow-dirty" in err


def test_allow_dirty_builds_the_last_commit_and_says_what_it_leaves_out(plugin_repo, tmp_path, capsys):
    (plugin_repo / "module.py").write_text("ANSWER = 2\n", encoding="utf-8")
    (plugin_repo / "new_module.py").write_text("NEW = True\n", encoding="utf-8")
    status, target = build(plugin_repo, tmp_path, "--allow-dirty")
    err = capsys.readouterr().err
    assert status == 0
    assert "WARNING" in err and "WITHOUT your uncommitted changes" in err
    assert " M module.py" in err and "?? new_module.py" in err
    assert shipped(target, "module.py") == "ANSWER = 1\n" and shipped(target, "new_module.py") is None


def test_an_untracked_file_alone_is_no_refusal_but_is_named(plugin_repo, tmp_path, capsys):
    (plugin_repo / "forgotten.py").write_text("X = 1\n", encoding="utf-8")
    status, target = build(plugin_repo, tmp_path)
    err = capsys.readouterr().err
    assert status == 0 and "forgotten.py" in err and shipped(target, "forgotten.py") is None
