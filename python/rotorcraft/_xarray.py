"""Sweep.to_xarray(): the sweep's arrays as an xarray Dataset over the grid's five axes."""

AXES = ("mass", "altitude", "gamma", "turn_rate", "speed")

# The trailing dimensions of the per-point arrays (after the point axis), by array name.
TRAILING = {
    "x_trim": ("state_full",),
    "u_trim": ("input",),
    "y_trim": ("output",),
    "A": ("state", "state_from"),
    "B": ("state", "input"),
    "C": ("output", "state"),
    "D": ("output", "input"),
    "x_op": ("state",),
    "eig_re": ("mode",),
    "eig_im": ("mode",),
}


def to_xarray(sweep):
    """An ``xarray.Dataset``: every per-point array on (mass, altitude, gamma, turn_rate,
    speed[, trailing dims]), the axes as coordinates (SI), the names as coordinates of the
    trailing dimensions."""
    try:
        import xarray as xr
    except ImportError as e:  # an optional dependency
        raise ImportError("Sweep.to_xarray needs xarray (pip install xarray)") from e
    a = sweep.arrays
    shape = tuple(int(n) for n in a["grid_shape"])
    points = 1
    for n in shape:
        points *= n
    coords = {axis: a[axis] for axis in AXES}
    names = {"state_full": "state_names_full", "input": "inputs", "output": "outputs",
             "state": "states", "state_from": "states"}
    for dim, key in names.items():
        if key in a and a[key].size:
            coords[dim] = list(a[key])
    data = {}
    for key, value in a.items():
        if key in AXES or key == "grid_shape" or value.ndim == 0 or value.shape[0] != points:
            continue
        if key.startswith("point_"):
            continue  # the coordinates themselves
        trailing = TRAILING.get(key, tuple(f"{key}_dim{i}" for i in range(value.ndim - 1)))
        dims = AXES + trailing
        for dim, n in zip(trailing, value.shape[1:]):
            if dim in coords and len(coords[dim]) != n:
                trailing = tuple(f"{key}_dim{i}" for i in range(value.ndim - 1))
                dims = AXES + trailing
                break
        data[key] = (dims, value.reshape(shape + value.shape[1:]))
    used = {d for dims, _ in data.values() for d in dims}
    return xr.Dataset(data, coords={k: v for k, v in coords.items() if k in used})
