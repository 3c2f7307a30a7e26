"""gnomon.linearize: the CLI's linear model as NumPy arrays."""
import json

import numpy as np
import pytest

import gnomon


def test_linearize_matches_the_cli_json(cli):
    lin = gnomon.linearize(gnomon.load_case("atmos_11"))
    printed = json.loads(cli("linearize", "atmos_11", "--format", "json").stdout)
    for key in ("A", "B", "C", "D"):
        assert isinstance(lin[key], np.ndarray)
        # The CLI prints the shortest text that reads back to the same double.
        np.testing.assert_array_equal(lin[key], np.array(printed[key]).reshape(lin[key].shape))
    assert [s["name"] for s in lin["states"]] == [s["name"] for s in printed["states"]]
    assert [m["name"] for m in lin["modes"]] == [m["name"] for m in printed["modes"]]
    assert lin["at_trim"] and lin["decoupled"]


def test_selection_and_bad_names():
    case = gnomon.load_case("atmos_11")
    lin = gnomon.linearize(case, states=["u", "w", "q", "theta"], inputs=["elevator"],
                           outputs=["altitudeMsl_ft"])
    assert lin["A"].shape == (4, 4) and lin["B"].shape == (4, 1) and lin["C"].shape == (1, 4)
    with pytest.raises(ValueError, match="--states: unknown state"):
        gnomon.linearize(case, states=["nope"])
    with pytest.raises(ValueError, match="--at"):
        gnomon.linearize(case, at=1e9)
