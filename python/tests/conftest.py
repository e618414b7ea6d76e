"""Shared fixtures: the paper's model and plan, and the flexarm tool of the same build (FLEXARM_CLI, set by ctest)."""
import csv
import io
import os
import pathlib
import subprocess

import numpy as np
import pytest

import flexarm

SOURCE_DIR = pathlib.Path(os.environ.get("FLEXARM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DEGREE = 0.017453292519943295769236907684886  # src/cli/units.hpp: the tool's degree, so that angles agree exactly


@pytest.fixture(scope="session")
def model():
    return flexarm.ModalModel.from_arm(flexarm.paper_arm(), 3)


@pytest.fixture(scope="session")
def plan(model):
    return flexarm.plan_rest_to_rest(model, 90 * DEGREE, 2.0)


def run_cli(*arguments):
    """The tool's CSV as a dict of float arrays (its numbers print in the shortest form that reads back exactly)."""
    tool = os.environ.get("FLEXARM_CLI")
    if not tool or not os.path.exists(tool):
        pytest.skip("the flexarm tool is not built (FLEXARM_CLI)")
    done = subprocess.run([tool, *arguments], check=True, capture_output=True, text=True)
    rows = list(csv.reader(io.StringIO(done.stdout)))
    values = np.array([[float(cell) for cell in row] for row in rows[1:]])
    return {name: values[:, k] for k, name in enumerate(rows[0])}


def cli_error(*arguments):
    """The tool's one-line error message for a bad command line."""
    tool = os.environ.get("FLEXARM_CLI")
    if not tool or not os.path.exists(tool):
        pytest.skip("the flexarm tool is not built (FLEXARM_CLI)")
    done = subprocess.run([tool, *arguments], capture_output=True, text=True)
    assert done.returncode != 0
    return done.stderr.strip()


def invalid_input(call):
    """The flexarm.InvalidInput (a ValueError) that call() raises."""
    with pytest.raises(ValueError) as raised:
        call()
    assert isinstance(raised.value, flexarm.InvalidInput)
    return raised.value


def message_of(call):
    """The message of the flexarm.InvalidInput that call() raises."""
    return str(invalid_input(call))
