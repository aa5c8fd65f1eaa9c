"""The examples in the module's docstrings run and print what they show."""
import doctest
import pathlib

import homotopath


def test_docstring_examples(monkeypatch):
    monkeypatch.chdir(pathlib.Path(__file__).resolve().parents[2])  # the examples name maps/
    result = doctest.testmod(homotopath)
    assert result.attempted > 0
    assert result.failed == 0
