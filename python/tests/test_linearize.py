"""rotorcraft.linearize against the CLI's `linearize --json`; numpy dtypes and shapes; the
StateSpace conversion (python-control)."""

import numpy as np
import pytest
from conftest import assert_arrays_same, assert_same

import rotorcraft


@pytest.fixture(scope="module")
def case(cli_json):
    args = ("linearize", "--aircraft", "bo105", "--blades", "4", "--speed", "80")
    return (rotorcraft.linearize("bo105", speed_kt=80, blades=4), cli_json(*args),
            rotorcraft.linearize("bo105", speed_kt=80, blades=4, reduce="rigid-body"),
            cli_json(*args, "--reduce", "rigid-body"))


def test_the_linear_model_is_the_clis(case):
    full, cli, rigid, cli_rigid = case
    assert_same(full.to_dict(), cli)
    assert_same(rigid.to_dict(), cli_rigid)
    for lin, ref in [(full, cli), (rigid, cli_rigid)]:
        for m in "ABCD":
            assert_arrays_same(getattr(lin, m), ref[m], m)
        assert lin.states == ref["states"] and lin.outputs == ref["outputs"]
        assert lin.inputs == ["theta0", "theta1s", "theta1c", "theta0tr"]
    assert rigid.reduced and not full.reduced and full.method == "classical"


def test_dtypes_and_shapes(case):
    full, _, rigid, _ = case
    n, m, p = len(full.states), len(full.inputs), len(full.outputs)
    for name, shape in [("A", (n, n)), ("B", (n, m)), ("C", (p, n)), ("D", (p, m))]:
        a = getattr(full, name)
        assert a.dtype == np.float64 and a.shape == shape, name
    assert full.x_op.shape == (n,) and full.y_op.shape == (p,) and full.u_op.shape == (4,)
    assert full.eigenvalues.dtype == np.complex128 and full.eigenvalues.shape == (n,)
    assert rigid.A.shape == (8, 8) and len(rigid.modes) == 8
    # The eigenvalues are those of A (numpy's, to round-off).
    ours = np.sort_complex(rigid.eigenvalues)
    numpys = np.sort_complex(np.linalg.eigvals(rigid.A))
    assert np.allclose(ours, numpys, rtol=1e-8, atol=1e-10)


def test_physics_of_the_rigid_body_model(case):
    _, _, rigid, _ = case
    i = rigid.states.index
    # Pitch damping M_q < 0 and heave damping Z_w < 0 in forward flight.
    assert rigid.A[i("q"), i("q")] < 0 and rigid.A[i("w"), i("w")] < 0
    # Collective up: more thrust, upwards (Z_theta0 < 0 in body axes, z down).
    assert rigid.B[i("w"), 0] < 0


def test_at_a_trim_linearizes_there_without_trimming_again(case):
    full, _, _, _ = case
    t = full.trim
    again = rotorcraft.linearize("bo105", at=t)
    assert_arrays_same(again.A, full.A, "A", rel=0)
    assert again.trim is t or again.trim.to_dict() == t.to_dict()


def test_to_statespace_builds_the_python_control_system(case):
    import control  # pinned in the project venv (tests/fmu/requirements.txt)
    _, _, rigid, _ = case
    sys = rigid.to_statespace()
    assert isinstance(sys, control.StateSpace)
    assert np.array_equal(sys.A, rigid.A) and np.array_equal(sys.D, rigid.D)
    assert list(sys.state_labels) == rigid.states
    assert list(sys.input_labels) == rigid.inputs
    assert np.allclose(np.sort_complex(sys.poles()), np.sort_complex(rigid.eigenvalues),
                       rtol=1e-8)
    # The step response of q to collective over 1 s starts at D and is finite.
    q = rigid.outputs.index("q")
    r = control.step_response(sys, T=np.linspace(0, 1, 101), input=0, output=q)
    assert np.isfinite(r.outputs).all()
