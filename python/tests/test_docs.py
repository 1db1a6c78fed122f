"""The package docstring's example runs as written."""

import doctest

import babble


def test_the_package_docstring():
    result = doctest.testmod(babble)
    assert result.attempted > 0 and result.failed == 0
