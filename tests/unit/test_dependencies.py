"""A missing or too-old package gives a plain-words message naming it and how to install it."""

from uavcoverage.plugin.dependencies import GEOMETRY, SOLVERS, Requirement, missing_message


def test_installed_requirements_give_no_message():
    assert missing_message(GEOMETRY + SOLVERS) is None


def test_missing_package_is_named_with_pip_and_qpip_instructions():
    message = missing_message((Requirement("no_such_package_xyz", "no-such-package>=1"),))
    assert "no_such_package_xyz" in message
    assert 'pip install --user "no-such-package>=1"' in message
    assert "qpip" in message
    assert "Traceback" not in message


def test_too_old_package_is_reported_with_the_needed_version():
    message = missing_message((Requirement("json", "json>=99", min_major=99),))
    assert "too old" in message and "json>=99" in message
