"""Every FMU binary of the plain workspace build (`cargo build --release --workspace`, which
`cargo xtask fmu` runs before packing) exports exactly the functions of its FMI version, and the
packed FMUs carry those very binaries."""

import os
import subprocess
import tomllib
import zipfile
from pathlib import Path

import pytest
from conftest import ROOT
from test_conformance import FMI2_FUNCTIONS
from test_fmi3 import FMI3_FUNCTIONS

TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
RELEASE = TARGET / "release"
# Where `cargo xtask fmu` packed them (the directory of $ROTORCRAFT_FMU).
FMU_DIR = Path(os.environ.get("ROTORCRAFT_FMU", TARGET / "fmu" / "Rotorcraft.fmu")).parent

# (library of the plain build, its FMI version, the FMU that packs it, the binary's path there)
BINARIES = [
    ("librotorcraft_fmi2.so", 2, "Rotorcraft.fmu", "binaries/linux64/Rotorcraft.so"),
    ("librotorcraft_fmi3.so", 3, "Rotorcraft3.fmu", "binaries/x86_64-linux/Rotorcraft3.so"),
    ("libturbulence_fmi2.so", 2, "Turbulence.fmu", "binaries/linux64/Turbulence.so"),
    ("libturbulence_fmi3.so", 3, "Turbulence3.fmu", "binaries/x86_64-linux/Turbulence3.so"),
    ("libautopilot_fmi2.so", 2, "Autopilot.fmu", "binaries/linux64/Autopilot.so"),
    ("libautopilot_fmi3.so", 3, "Autopilot3.fmu", "binaries/x86_64-linux/Autopilot3.so"),
    ("libmass_spring_damper.so", 2, "MassSpringDamper.fmu",
     "binaries/linux64/MassSpringDamper.so"),
]

# The control FMUs and the example have no Model Exchange interface, but export its functions
# (they return an error with the reason): every FMI 2.0 binary exports the same set.
EXPECTED = {2: FMI2_FUNCTIONS, 3: FMI3_FUNCTIONS}


def exports(path):
    out = subprocess.run(["nm", "-D", "--defined-only", str(path)],
                         capture_output=True, text=True, check=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


@pytest.mark.parametrize("library,version,fmu,member", BINARIES, ids=[b[0] for b in BINARIES])
def test_each_binary_exports_exactly_its_versions_functions(library, version, fmu, member):
    path = RELEASE / library
    assert path.is_file(), f"{path} is missing: run `cargo build --release --workspace`"
    assert exports(path) == EXPECTED[version]


@pytest.mark.parametrize("library,version,fmu,member", BINARIES, ids=[b[0] for b in BINARIES])
def test_the_fmu_carries_the_plain_builds_binary(library, version, fmu, member):
    with zipfile.ZipFile(FMU_DIR / fmu) as z:
        assert z.read(member) == (RELEASE / library).read_bytes()


def test_the_root_crate_is_a_plain_library():
    """No cdylib of the rotorcraft library, no `links`, no features: its FMU binaries are the
    thin crates, each one macro call."""
    manifest = tomllib.loads((ROOT / "Cargo.toml").read_text())
    assert "links" not in manifest["package"]
    assert manifest.get("lib", {}).get("crate-type", ["lib"]) in (["lib"], ["rlib"])
    assert "features" not in manifest
    for crate in ["fmus/rotorcraft-fmi2", "fmi3", "fmus/turbulence-fmi2", "fmus/turbulence-fmi3",
                  "fmus/autopilot-fmi2", "fmus/autopilot-fmi3"]:
        lib = tomllib.loads((ROOT / crate / "Cargo.toml").read_text())["lib"]
        assert lib["crate-type"] == ["cdylib"], crate
        code = [line for line in (ROOT / crate / "src" / "lib.rs").read_text().splitlines()
                if line.strip() and not line.lstrip().startswith(("//", "#"))
                and line.strip() != "mod tests;"]
        assert len(code) == 1 and "export_fmi" in code[0], (crate, code)
