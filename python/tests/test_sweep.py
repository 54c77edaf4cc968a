"""rotorcraft.sweep against the CLI's `sweep --database`: the same arrays, names and shapes;
the xarray Dataset."""

import numpy as np
import pytest
from conftest import FOOT, assert_arrays_same

import rotorcraft

SPEEDS = [0, 40, 80]
ALTITUDES_FT = [0, 3000]


@pytest.fixture(scope="module")
def both(cli, tmp_path_factory):
    db = tmp_path_factory.mktemp("sweep") / "db.npz"
    code, _, err = cli("sweep", "--aircraft", "bo105", "--blades", "4", "--from", "0", "--to",
                       "80", "--step", "40", "--altitude", ",".join(map(str, ALTITUDES_FT)),
                       "--linearize", "--database", db, "--threads", "2", "--out", db.with_suffix(".csv"))
    assert code == 0, err
    ours = rotorcraft.sweep("bo105", SPEEDS, [h * FOOT for h in ALTITUDES_FT], blades=4,
                            linearize=True, threads=2, progress=False)
    return ours, dict(np.load(db))


def test_the_arrays_are_the_clis_database(both):
    ours, cli = both
    assert set(ours.keys()) == set(cli)
    for name, ref in cli.items():
        assert_arrays_same(ours[name], ref, name)
        assert ours[name].dtype.kind == ref.dtype.kind, name


def test_shapes_and_contents(both):
    ours, _ = both
    p = len(SPEEDS) * len(ALTITUDES_FT)
    assert len(ours) == p and ours.grid_shape == (1, 2, 1, 1, 3)
    n = len(ours["states"])
    assert ours["A"].shape == (p, n, n) and ours["B"].shape == (p, n, 4)
    assert ours["converged"].dtype == np.bool_ and ours["converged"].all()
    assert ours["x_trim"].dtype == np.float64
    assert np.allclose(ours["speed"], np.array(SPEEDS) * 1852 / 3600)
    # Physics: forward flight needs less power than hover (the bucket); hover at 3000 ft,
    # in thinner air, more than at sea level.
    power = ours["y_trim"][:, list(ours["outputs"]).index("power")].reshape(2, 3)
    assert (power[:, 1:] < power[:, :1]).all() and power[1, 0] > power[0, 0]
    assert len(ours.trims) == p and all(t["converged"] for t in ours.trims)
    assert ours.trims[4]["altitude_m"] == pytest.approx(3000 * FOOT)


def test_to_xarray(both):
    import xarray  # pinned in the project venv

    ours, _ = both
    ds = ours.to_xarray()
    assert isinstance(ds, xarray.Dataset)
    assert ds["A"].dims[:5] == ("mass", "altitude", "gamma", "turn_rate", "speed")
    a = ds["A"].isel(mass=0, altitude=1, gamma=0, turn_rate=0, speed=2).values
    assert np.array_equal(a, ours["A"][5])
    power = ds["y_trim"].sel(output="power").isel(mass=0, gamma=0, turn_rate=0)
    assert power.shape == (2, 3)


def test_the_progress_bar_counts_every_point(monkeypatch):
    import tqdm.auto

    counts = []

    class Bar:
        def __init__(self, total, **_):
            self.total, self.n = total, 0

        def update(self, k):
            self.n += k

        def close(self):
            counts.append((self.total, self.n))

    monkeypatch.setattr(tqdm.auto, "tqdm", Bar)
    rotorcraft.sweep("bo105", [20, 40], blades=4)
    assert counts == [(2, 2)]
