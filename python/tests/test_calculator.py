"""The calculator's three documented set-ups (docs/python.md) against the C++ API
(tests/reference.cpp derives them the same way), and the command line."""
import os
import subprocess

import pytest

from cohesive import calc
from conftest import assert_close

CASES = {
    "glass_beads": dict(law="jkr_hooke", youngs=60e9, poisson=0.23, gamma=0.1, density=2500,
                        diameter=50e-6, restitution=0.8, impact_speed=0.01, pressure=1000),
    "wet_sand": dict(law="dmt_hertz", youngs=70e9, poisson=0.17, gamma=0.072, density=2650,
                     diameter=200e-6, restitution=0.5, impact_speed=0.1, pressure=1000),
    "fine_powder": dict(law="dmt_hooke_hysteretic", youngs=10e9, poisson=0.3, gamma=0.05,
                        density=1500, diameter=10e-6, quality_factor=5.0, stiffness_ratio=2.0,
                        impact_speed=0.1, pressure=200),
}

ARGS = {
    "glass_beads": "--law jkr_hooke --youngs 60e9 --poisson 0.23 --gamma 0.1 --density 2500 "
                   "--diameter 50e-6 --restitution 0.8 --impact-speed 0.01 --pressure 1000",
    "wet_sand": "--law dmt_hertz --youngs 70e9 --poisson 0.17 --gamma 0.072 --density 2650 "
                "--diameter 200e-6 --restitution 0.5 --impact-speed 0.1 --pressure 1000",
    "fine_powder": "--law dmt_hooke_hysteretic --youngs 10e9 --poisson 0.3 --gamma 0.05 "
                   "--density 1500 --diameter 10e-6 --quality-factor 5 --impact-speed 0.1 "
                   "--pressure 200",
}


@pytest.mark.parametrize("case", list(CASES))
def test_case_against_cpp(ref, case):
    r = calc.compute(**CASES[case])
    expected = ref["calc"][case]
    for key, value in expected.items():
        if isinstance(value, bool):
            assert r[key] == value, key
        else:
            assert_close(r[key], value, f"{case}.{key}")
    assert_close(r["equilibrium_overlap_over_diameter"],
                 expected["equilibrium_overlap"] / CASES[case]["diameter"], "delta_eq/d")


def test_glass_beads_answer():
    """The question: 50 um glass beads, E = 60 GPa, gamma = 0.1 J/m^2, e = 0.8: do they stick
    at 1 cm/s? The report answers it, and states its conventions."""
    r = calc.compute(**CASES["glass_beads"])
    text = calc.format_report(r)
    assert r["sticks"] and r["critical_velocity"] > 0.01
    for words in ("STICKS", "critical sticking velocity", "recommended time step",
                  "gamma per surface", "m_eff = m/2", "N > 0 repulsive", "delta_eq / d",
                  "effective cohesion C_eff"):
        assert words in text, words


@pytest.mark.parametrize("case", list(CASES))
def test_command_line(case, tmp_path):
    exe = os.environ.get("COHESIVE_CALC")
    if not exe:
        pytest.skip("COHESIVE_CALC is not set; run through ctest")
    args = [exe] + ARGS[case].split() + ["--csv", str(tmp_path), "--plot", str(tmp_path)]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    assert "conventions:" in out and "recommended time step" in out
    law = CASES[case]["law"]
    for suffix in ("force.csv", "restitution.csv", "force.png", "restitution.png"):
        assert (tmp_path / f"{law}_{suffix}").stat().st_size > 0


def test_command_line_errors():
    exe = os.environ.get("COHESIVE_CALC")
    if not exe:
        pytest.skip("COHESIVE_CALC is not set; run through ctest")
    p = subprocess.run([exe] + ARGS["glass_beads"].replace("0.23", "0.7").split(),
                       capture_output=True, text=True)
    assert p.returncode == 2
    assert "poisson_i = 0.69999999999999996 is invalid: must lie in (-1, 0.5)" in p.stderr


def test_example_script(tmp_path):
    script = os.environ.get("COHESIVE_EXAMPLE")
    if not script or not os.path.exists(script):
        pytest.skip("COHESIVE_EXAMPLE is not set; run through ctest")
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run([os.sys.executable, script, str(tmp_path)], check=True,
                         capture_output=True, text=True, env=env).stdout
    assert "stick" in out
