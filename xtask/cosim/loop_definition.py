"""The closed loop, defined once: its three components, their connections and parameters.

The SSP and OSP writers (`system_files.py`), the fmpy master (`fmpy_master.py`) and the Dask
campaign (`campaign.py`) all read the loop from here, so the system files and the masters
cannot drift apart. Variable names are the FMUs' (Rotorcraft.fmu's modelDescription.xml, and
the contract of Autopilot.fmu and Turbulence.fmu); every value is SI (m, m/s, rad).

    Turbulence --wind_N, wind_E, wind_D--> Rotorcraft --p q r phi theta psi h V_T gamma u v
    x_N y_E h_dot--> Autopilot --d_theta0 d_theta1s d_theta1c d_theta0tr--> Rotorcraft
    Rotorcraft --V_T, h, psi--> Turbulence (V, h, psi: the Dryden scale lengths and axes)
"""

from dataclasses import dataclass, replace

KNOT = 1852.0 / 3600.0  # m/s

ROTORCRAFT, AUTOPILOT, TURBULENCE = "rotorcraft", "autopilot", "turbulence"
FMU_FILES = {ROTORCRAFT: "Rotorcraft.fmu", AUTOPILOT: "Autopilot.fmu", TURBULENCE: "Turbulence.fmu"}

# The rotorcraft's outputs the autopilot reads, under the same names. The altitude hold damps
# with the climb rate h_dot (-d(z_D)/dt); V_T and gamma are wired but not used by the laws
# (V_T sin(gamma) is noise in hover, where gamma of a ground speed near 0 swings +/-90 deg).
SENSED = ["p", "q", "r", "phi", "theta", "psi", "h", "V_T", "gamma", "u", "v", "x_N", "y_E",
          "h_dot"]
# The autopilot's outputs: increments to the trimmed controls (rad), same names on both sides.
CONTROLS = ["d_theta0", "d_theta1s", "d_theta1c", "d_theta0tr"]
WIND = ["wind_N", "wind_E", "wind_D"]  # earth axes NED, m/s
# Rotorcraft output -> Turbulence input.
TURBULENCE_FROM_ROTORCRAFT = [("V_T", "V"), ("h", "h"), ("psi", "psi")]

# Moderate turbulence of MIL-HDBK-1797: W20 = 30 kt (the wind speed at 20 ft), sigma_w = 0.1 W20.
W20_MODERATE = 30.0 * KNOT
# The deterministic disturbance of the N/rev comparison without turbulence: a 5 m/s side wind
# from t = 0 on the aircraft trimmed in calm air (a sharp-edged side gust), W20 = 0.
SIDE_GUST = 5.0  # m/s, from the west (mean_wind_E > 0 blows towards the east)
# Communication step of every master. The AW09's main rotor turns at 39 rad/s (6.2 Hz), so its
# N/rev with N = 5 is 31 Hz; 0.005 s (200 Hz, Nyquist 100 Hz) samples it 6.4 times a period, so
# the N/rev content that real blades feed through the autopilot's rate feedback is resolved
# and not aliased (0.01 s would leave 3.2 samples a period, 2N/rev = 62 Hz folded to 38 Hz).
COMM_STEP = 0.005
TRIM_ALTITUDE = 150.0  # m (about 500 ft): inside the Dryden low-altitude range (h < 1000 ft)


@dataclass(frozen=True)
class Case:
    """One closed-loop run: aircraft, trim speed, blade mode, turbulence and duration."""

    aircraft: str = "aw09"
    speed_kt: float = 60.0
    n_v: int = 0  # 0: real blades; N_V >= N: virtual blades
    seed: int = 1
    w20: float = W20_MODERATE  # m/s
    mean_wind_N: float = 0.0  # m/s, the turbulence's mean wind, set after the trim
    mean_wind_E: float = 0.0  # m/s
    duration: float = 60.0  # s
    step: float = COMM_STEP  # s
    altitude: float = TRIM_ALTITUDE  # m
    autopilot: bool = True  # False: the autopilot's outputs are not connected
    altitude_hold: bool = True  # the autopilot's enable_altitude

    def with_(self, **changes):
        return replace(self, **changes)

    def label(self):
        blades = "real blades" if self.n_v == 0 else f"N_V = {self.n_v}"
        loop = "" if self.autopilot else ", open loop"
        loop += "" if self.altitude_hold else ", altitude hold off"
        air = f"W20 {self.w20 / KNOT:g} kt" if self.w20 > 0 else "no turbulence"
        if self.mean_wind_N or self.mean_wind_E:
            air += f", wind N {self.mean_wind_N:g} E {self.mean_wind_E:g} m/s"
        return f"{self.aircraft} {self.speed_kt:g} kt, {blades}, {air}, seed {self.seed}{loop}"


def connections(autopilot=True):
    """(source component, output, destination component, input), in a fixed order.

    Without the autopilot its outputs are left unconnected: the rotorcraft's control inputs
    keep their start value 0, i.e. the trimmed controls (the autopilot still runs and reads
    the rotorcraft, so the open loop differs from the closed one only in these four wires)."""
    wires = [(ROTORCRAFT, name, AUTOPILOT, name) for name in SENSED]
    if autopilot:
        wires += [(AUTOPILOT, name, ROTORCRAFT, name) for name in CONTROLS]
    wires += [(TURBULENCE, name, ROTORCRAFT, name) for name in WIND]
    wires += [(ROTORCRAFT, out, TURBULENCE, inp) for out, inp in TURBULENCE_FROM_ROTORCRAFT]
    return wires


# The rotorcraft FMU's Integer parameter `aircraft_type`: a built-in aircraft without the
# String parameter `aircraft` (String parameters are the least supported type among importers
# and SSP engines); 0 = custom, the String parameter decides.
AIRCRAFT_TYPES = {"bo105": 1, "aw09": 2, "xv15": 3}


def aircraft_parameter(aircraft):
    """The rotorcraft parameter that selects `aircraft`: `aircraft_type` (Integer) for a
    built-in aircraft, else the String `aircraft` (a TOML file in the FMU's resources)."""
    if aircraft.lower() in AIRCRAFT_TYPES:
        return {"aircraft_type": AIRCRAFT_TYPES[aircraft.lower()]}
    return {"aircraft": aircraft}


def parameters(case):
    """Parameter values by component (name -> value; str, int, bool or float). No String for
    a built-in aircraft ([`aircraft_parameter`])."""
    return {
        ROTORCRAFT: {
            **aircraft_parameter(case.aircraft),
            "N_V": int(case.n_v),
            "V_trim": case.speed_kt * KNOT,
            "h_trim": float(case.altitude),
        },
        AUTOPILOT: {"capture_references": True, "enable_altitude": bool(case.altitude_hold)},
        TURBULENCE: {"seed": int(case.seed), "W20": float(case.w20)},
    }


def after_initialization(case):
    """Tunable parameters set after the initialization (the trim), before the first step:
    the mean wind, so that the aircraft trimmed without it meets it as a sharp-edged gust at
    t = 0. (A system file cannot express this; its runs have no mean wind.)"""
    wind = {"mean_wind_N": float(case.mean_wind_N), "mean_wind_E": float(case.mean_wind_E)}
    return {TURBULENCE: {k: v for k, v in wind.items() if v != 0.0}}


# The order in which the fmpy master calls the components (instantiation, leaving
# initialization, doStep); with the Jacobi scheme the results do not depend on it.
INIT_ORDER = [ROTORCRAFT, TURBULENCE, AUTOPILOT]
