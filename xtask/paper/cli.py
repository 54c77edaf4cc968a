"""The `rotorcraft` CLI (DESIGN.md 7) as the study calls it: trim and linearize, JSON out."""

import json
import subprocess


def number(value):
    return value if isinstance(value, str) else f"{value:g}"


class Cli:
    def __init__(self, binary):
        self.binary = str(binary)

    def _json(self, args):
        done = subprocess.run([self.binary, *args, "--json"], capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"rotorcraft {' '.join(args)}: {done.stderr.strip()}")
        return json.loads(done.stdout)

    @staticmethod
    def blades(n_v):
        return "real" if n_v == 0 else str(n_v)

    def command(self, verb, aircraft, speed_kt, n_v, altitude_ft, *extra):
        """Arguments of one call; a string argument is a placeholder shown in the report."""
        return [verb, "--aircraft", aircraft, "--speed", number(speed_kt), "--altitude",
                number(altitude_ft), "--blades", self.blades(n_v), *extra]

    def trim(self, aircraft, speed_kt, n_v, altitude_ft):
        return self._json(self.command("trim", aircraft, speed_kt, n_v, altitude_ft))

    def linearize(self, aircraft, speed_kt, n_v, altitude_ft, method):
        return self._json(self.command("linearize", aircraft, speed_kt, n_v, altitude_ft,
                                       "--method", method))

    def shell(self, verb, aircraft, speed_kt, n_v, altitude_ft, *extra):
        """The command line a reader can paste to reproduce one number."""
        return "rotorcraft " + " ".join(self.command(verb, aircraft, speed_kt, n_v, altitude_ft, *extra)) + " --json"
