"""The study's one call site of the CLI (xtask/paper/cli.py, `Cli._json`) now runs through the
package: it must give what the CLI prints for the study's argument lists, errors included, so
that the report's numbers stay the CLI's."""

import sys

import pytest
from conftest import ROOT, assert_same

sys.path.insert(0, str(ROOT / "xtask" / "paper"))
from cli import Cli  # noqa: E402


@pytest.fixture(scope="module")
def study_cli(cli_path):
    return Cli(cli_path)


CASES = [
    ("trim", "bo105", 60, 4, 1000, "--flap-coordinates", "auto"),
    ("trim", "aw09", 0, 0, 0, "--flap-coordinates", "auto"),
    ("trim", "bo105", 80, 8, 0, "--flap-coordinates", "paper"),
    ("trim", "xv15", 150, 6, 1000, "--nacelle", "30", "--flap-coordinates", "auto"),
    ("linearize", "bo105", 80, 4, 0, "--method", "classical", "--reduce", "rigid-body"),
    ("linearize", "aw09", 60, 5, 1000, "--method", "classical"),
]


@pytest.mark.parametrize("case", CASES, ids=lambda c: " ".join(map(str, c[:4])))
def test_the_study_gets_the_clis_json(study_cli, cli_json, case):
    verb, aircraft, kt, n_v, alt, *extra = case
    args = study_cli.command(verb, aircraft, kt, n_v, alt, *extra)
    assert_same(study_cli._json(args), cli_json(*args))


def test_the_study_gets_the_clis_error(study_cli, cli_error):
    args = study_cli.command("trim", "bo105", 60, 2, 0, "--flap-coordinates", "auto")
    assert study_cli.try_trim("bo105", 60, 2, 0) == cli_error(*args)
