"""gnomon.gradient: the adjoint gradient as a NumPy array, against forward sensitivities."""
import numpy as np
import pytest

import gnomon


def test_gradient_matches_forward_sensitivities():
    case = gnomon.load_case("atmos_09")
    params = ["cannonball_aero:CD", "initial.altitude_ft"]
    g = gnomon.gradient(case, "altitudeMsl_ft@12", params)
    assert isinstance(g["gradient"], np.ndarray) and g["params"] == params
    s = gnomon.sensitivity(case, params)
    row = int(np.argmin(np.abs(s["values"][:, s["columns"].index("time")] - 12.0)))
    forward = s["derivatives"][row, s["columns"].index("altitudeMsl_ft"), :]
    np.testing.assert_allclose(g["gradient"], forward, rtol=1e-6)
    assert g["value"] == pytest.approx(s["values"][row, s["columns"].index("altitudeMsl_ft")],
                                       rel=1e-9)


def test_gradient_refuses_bad_input_with_the_cli_message():
    with pytest.raises(ValueError, match="no column 'frob_ft'"):
        gnomon.gradient(gnomon.load_case("atmos_09"), "frob_ft@1", ["initial.altitude_ft"])


def test_gradient_of_a_trimmed_case_retrims_unless_hold_trim():
    # CZ0's point read at the trim: with the trim held the lift deficit drops the F-16 by tens
    # of metres in 20 s; re-trimmed, the autopilot flies nearly the same path (docs/adjoint.md).
    case = gnomon.load_case("atmos_13p1")
    point = ["F16_aero:CZ0_table_def[3]"]
    held = gnomon.gradient(case, "altitudeMsl_m@20", point, hold_trim=True, units="si")
    retrim = gnomon.gradient(case, "altitudeMsl_m@20", point, units="si")
    assert held["gradient"][0] < -10.0
    assert abs(retrim["gradient"][0]) < 0.1 * abs(held["gradient"][0])


def test_gradient_at_a_stop_matches_forward_sensitivities_last_row():
    # The cannonball climbing through 10 500 ft (about 20.6 s): the objective moves with the
    # stop time (docs/adjoint.md, "At a stop").
    case = gnomon.load_case("atmos_09").replace(stop={"when": "altitudeMsl_ft above 10500"})
    params = ["cannonball_aero:CD", "initial.altitude_ft"]
    g = gnomon.gradient(case, "longitude_deg@stop", params)
    s = gnomon.sensitivity(case, params)
    k = s["columns"].index("longitude_deg")
    np.testing.assert_allclose(g["gradient"], s["derivatives"][-1, k, :], rtol=1e-6)
    with pytest.raises(ValueError, match="does not stop"):
        gnomon.gradient(gnomon.load_case("atmos_09"), "longitude_deg@stop", params)
