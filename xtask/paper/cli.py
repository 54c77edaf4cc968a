"""The `rotorcraft` CLI (DESIGN.md 7) as the study calls it: trim and linearize, JSON out.

The calls run in this process through the Python package (`import rotorcraft`, python/,
installed into the venv by `cargo xtask paper`), which gives the CLI's JSON objects for the
same arguments; the command lines (`shell`) stay what a reader pastes to reproduce a number.
"""

import argparse


def number(value):
    return value if isinstance(value, str) else f"{value:g}"


FOOT = 0.3048

# The CLI arguments the study passes (`Cli.command` and its extras).
_ARGS = argparse.ArgumentParser(prog="rotorcraft", add_help=False)
_ARGS.add_argument("verb", choices=["trim", "linearize"])
for _flag in ["--aircraft", "--speed", "--blades"]:
    _ARGS.add_argument(_flag, required=True)
_ARGS.add_argument("--altitude", default="0")
_ARGS.add_argument("--flap-coordinates", default="auto")
_ARGS.add_argument("--nacelle")
_ARGS.add_argument("--method", default="classical")
_ARGS.add_argument("--reduce")


class Cli:
    def __init__(self, binary):
        self.binary = str(binary)

    def _json(self, args):
        """What `rotorcraft ARGS --json` prints, from the package."""
        import rotorcraft

        a = _ARGS.parse_args(args)
        case = dict(speed_kt=float(a.speed), altitude_m=float(a.altitude) * FOOT,
                    blades=a.blades if a.blades == "real" else int(a.blades),
                    flap_coordinates=a.flap_coordinates,
                    nacelle_deg=None if a.nacelle is None else float(a.nacelle))
        try:
            if a.verb == "trim":
                return rotorcraft.trim(a.aircraft, **case).to_dict()
            return rotorcraft.linearize(a.aircraft, **case, method=a.method,
                                        reduce=a.reduce).to_dict()
        except rotorcraft.RotorcraftError as e:
            raise RuntimeError(f"rotorcraft {' '.join(args)}: rotorcraft: error: {e}") from e

    @staticmethod
    def blades(n_v):
        return "real" if n_v == 0 else str(n_v)

    def command(self, verb, aircraft, speed_kt, n_v, altitude_ft, *extra):
        """Arguments of one call; a string argument is a placeholder shown in the report."""
        return [verb, "--aircraft", aircraft, "--speed", number(speed_kt), "--altitude",
                number(altitude_ft), "--blades", self.blades(n_v), *extra]

    def trim(self, aircraft, speed_kt, n_v, altitude_ft, flap="auto"):
        """`flap`: the virtual blades' flap coordinates, `auto`, `paper` or a harmonic order."""
        return self._json(self.command("trim", aircraft, speed_kt, n_v, altitude_ft,
                                       "--flap-coordinates", str(flap)))

    def try_trim(self, aircraft, speed_kt, n_v, altitude_ft, flap="auto"):
        """`trim`, or the CLI's one-line error message as a string if there is no trim."""
        try:
            return self.trim(aircraft, speed_kt, n_v, altitude_ft, flap)
        except RuntimeError as e:
            return str(e).rsplit("error: ", 1)[-1]

    def linearize(self, aircraft, speed_kt, n_v, altitude_ft, method, *extra):
        return self._json(self.command("linearize", aircraft, speed_kt, n_v, altitude_ft,
                                       "--method", method, *extra))

    def shell(self, verb, aircraft, speed_kt, n_v, altitude_ft, *extra):
        """The command line a reader can paste to reproduce one number."""
        return "rotorcraft " + " ".join(self.command(verb, aircraft, speed_kt, n_v, altitude_ft, *extra)) + " --json"
