"""The import paths the README documented before the restructure still work for one release, with a
warning."""
import importlib
import sys

import pytest


@pytest.mark.parametrize(("old", "new", "name"), [("decomposition", "geometry.decomposition", "decompose"),
                                                   ("solve", "planner", "plan_mission")])
def test_old_path_gives_the_same_function_and_says_where_it_moved(old, new, name):
    sys.modules.pop(f"uavcoverage.plugin.core.{old}", None)
    with pytest.warns(DeprecationWarning, match=f"core.{new}"):
        shim = importlib.import_module(f"uavcoverage.plugin.core.{old}")
    assert getattr(shim, name) is getattr(importlib.import_module(f"uavcoverage.plugin.core.{new}"), name)
