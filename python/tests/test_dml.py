"""gnomon.dml: evaluation against the check data written in the files themselves (AIAA S-119
checkData), and the self-description read back with a plain XML parser."""
import os
import xml.etree.ElementTree as ET

import pytest

import gnomon
from conftest import SOURCE_DIR

AERO = os.path.join(SOURCE_DIR, "models", "data", "F16_aero.dml")
UNCERTAINTY = os.path.join(SOURCE_DIR, "models", "dml", "conformance", "uncertainty.dml")
NS = {"d": "http://daveml.org/2010/DAVEML"}


def static_shots(path):
    root = ET.parse(path).getroot()
    for shot in root.iterfind(".//d:checkData/d:staticShot", NS):
        inputs = {s.findtext("d:signalName", namespaces=NS).strip():
                  float(s.findtext("d:signalValue", namespaces=NS))
                  for s in shot.iterfind("d:checkInputs/d:signal", NS)}
        outputs = [(s.findtext("d:signalName", namespaces=NS).strip(),
                    float(s.findtext("d:signalValue", namespaces=NS)),
                    float(s.findtext("d:tol", namespaces=NS)))
                   for s in shot.iterfind("d:checkOutputs/d:signal", NS)]
        yield shot.get("name"), inputs, outputs


def test_eval_reproduces_the_files_check_data():
    m = gnomon.dml.load(AERO)
    shots = list(static_shots(AERO))
    assert shots
    names = {v["name"]: v["long_name"] for v in m.outputs}
    for name, inputs, outputs in shots:
        got = m.eval(**inputs)
        for signal, expected, tol in outputs:
            # A check signal names a variable by its name attribute or varID.
            var = signal if signal in got else next(k for k, v in names.items() if v == signal)
            assert abs(got[var] - expected) <= tol, (name, signal, got[var], expected)


def test_check_passes_like_the_cli():
    report = gnomon.dml.load(AERO).check()
    assert report["passed"]
    assert len(report["shots"]) == len(list(static_shots(AERO)))
    for s in report["shots"]:
        assert s["passed"] and s["worst_ratio"] <= 1.0
        assert s["first_bad_internal"] is None and s["first_bad_output"] is None


def test_inputs_and_outputs_describe_themselves():
    m = gnomon.dml.load(AERO)
    root = ET.parse(AERO).getroot()
    declared = {}
    for v in root.iterfind("d:variableDef", NS):
        if v.find("d:isInput", NS) is not None:
            declared[v.get("varID")] = (v.get("units"), (v.findtext("d:description", "",
                                                                      NS) or "").strip())
    assert [v["name"] for v in m.inputs] == list(declared)
    for v in m.inputs:
        assert v["units"] == declared[v["name"]][0]
        assert " ".join(v["description"].split()) == " ".join(declared[v["name"]][1].split())
    assert m.outputs and all({"name", "units", "description"} <= set(v) for v in m.outputs)


def test_uncertain_parameters():
    m = gnomon.dml.load(UNCERTAINTY)
    by_name = {p["name"]: p for p in m.uncertain_parameters}
    # From the file: k1 normal, 3 sigma = 0.3, additive; k3 uniform [0.9, 1.1], multiplicative.
    k1 = by_name["uncertainty:k1"]
    assert (k1["pdf"], k1["num_sigmas"], k1["lower"], k1["effect"]) == ("normal", 3.0, 0.3, "additive")
    assert k1["units"] == "nd" and k1["nominal"] == 5.0
    k3 = by_name["uncertainty:k3"]
    assert (k3["pdf"], k3["lower"], k3["upper"], k3["effect"]) == ("uniform", 0.9, 1.1, "multiplicative")
    assert "uncertainty:T[1;0]" in by_name and by_name["uncertainty:T[1;0]"]["point"] == [1, 0]
    # The nominal model at x = w = 0.5 is 12 (the file's own comment works it out by hand).
    assert m.eval(x=0.5, w=0.5)["y"] == pytest.approx(12.0, abs=1e-12)
