# The checks of `make lint`, as local hooks on the tools of the project venv (run `make setup` first;
# pre-commit itself is not in requirements-dev.txt: `pipx install pre-commit`, then `pre-commit install`).
# ruff and mypy read pyproject.toml; vermin's flags are the Makefile's VERMIN_FLAGS, keep them the same.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff
        entry: .venv/bin/ruff check --force-exclude
        language: system
        types: [python]
      - id: mypy
        name: mypy (plugin/core)
        # the whole of plugin/core (files= in pyproject.toml), not only the changed files
        entry: .venv/bin/mypy
        language: system
        types: [python]
        files: ^plugin/core/
        pass_filenames: false
      - id: vermin
        name: vermin (Python 3.9)
        entry: .venv/bin/vermin -t=3.9- --violations --no-tips --no-eval-annotations --no-make-paths-absolute -q -vvv
        language: system
        types: [python]
        files: ^(plugin/.*|__init__)\.py$
      - id: bandit
        name: bandit (what plugins.qgis.org scans)
        entry: .venv/bin/bandit -q
        language: system
        types: [python]
        files: ^(plugin/.*|__init__)\.py$
