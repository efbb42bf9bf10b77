"""The command line: JSON contracts and one-line errors with a non-zero exit.

Most cases call the command line in this process (``run_cli``, the same ``main`` a user's ``python -m railride``
runs); each command and each kind of mistake also runs once as a user runs it, in a fresh interpreter
(``run_cli_process``): its exit status, its streams and what it prints come from the real entry point.
"""

import json
import subprocess
import sys

import pytest

import railride as rr

# (args, words in the one error line, run in a fresh interpreter too): a value the library refuses and a usage
# error argparse reports run as a user runs them; the rest in this process
MISTAKES = [
    (["comfort", "--speed", "-5"], "speed_kmh must be finite and > 0", True),
    ([], "required", True),
    (["comfort", "--speed", "0"], "speed_kmh must be finite and > 0", False),
    (["comfort", "--speed", "fast"], "--speed 'fast' is not a number", False),
    (["comfort", "--speed", "100", "--track", "medium"], "unknown track quality", False),
    (["filtering", "--frequency", "0"], "f_hz must be finite and > 0", False),
    (["filtering", "--frequency", "8", "--nmax", "0"], "n_max", False),
    (["filtering", "--frequency", "8", "--nmax", "100000000"], "n_max", False),
    (["filtering", "--frequency", "1e308"], "above the largest accepted frequency", False),
    (["modes", "--vehicle", "missing.json"], "cannot read vehicle file", False),
    (["comfort"], "required", False),
]


def test_the_command_line_starts_without_the_slow_imports_its_common_commands_do_not_need():
    """scipy.signal, scipy.stats, scipy.optimize and matplotlib take seconds to import: importing the command line
    needs none of them (a mistake is refused at once), and `railride comfort` only scipy.optimize (the modes), with
    its table (--csv) too; the standard method, the figures and the claims import the rest where they run."""
    slow = "('scipy.signal', 'scipy.stats', 'scipy.optimize', 'matplotlib')"
    code = (
        f"import sys; from railride.cli import main; print([m for m in {slow} if m in sys.modules]); "
        f"main(['comfort', '--speed', '250']); print([m for m in {slow} if m in sys.modules]); "
        f"main(['comfort', '--speed', '250', '--csv']); print([m for m in {slow} if m in sys.modules])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    printed = [line for line in lines if line.startswith("[")]
    assert printed == ["[]", "['scipy.optimize']", "['scipy.optimize']"], out.stdout


def test_comfort_json_gives_the_three_points_and_the_inputs(run_cli):
    out = run_cli("comfort", "--speed", "250", "--track", "low", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert set(data["N_MV"]) == {"C", "B1", "B2"}
    assert data["speed_kmh"] == 250 and data["track"] == "low"
    assert data["N_MV"]["C"] == pytest.approx(1.91, rel=0.02)
    assert data["vehicle"]["bending_stiffness"] == 3.02e9


def test_modes_json_lists_every_mode_with_name_frequency_and_damping(run_cli_process):
    out = run_cli_process("modes", "--json")
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    data = doc["modes"]
    assert len(data) == 7
    assert all(set(m) == {"name", "frequency_hz", "damping_ratio"} for m in data)
    assert "carbody bending" in {m["name"] for m in data}
    assert doc["vehicle"] == rr.PAPER_VEHICLE.as_dict() and doc["vehicle_description"].endswith("Table 1 of the paper")


def test_filtering_json_gives_velocities_by_wheelbase_and_motion(run_cli_process):
    out = run_cli_process("filtering", "--frequency", "8", "--nmax", "3", "--json")
    assert out.returncode == 0, out.stderr
    fams = json.loads(out.stdout)["families"]
    assert [f["equation"] for f in fams] == [28, 29, 30, 31]
    assert fams[2]["wheelbase"] == "carbody" and fams[2]["speed_kmh"][1] == pytest.approx(364.8, abs=0.1)


def test_text_output_is_readable(run_cli_process):
    out = run_cli_process("comfort", "--speed", "120")
    assert out.returncode == 0 and "B2" in out.stdout


def test_vehicle_file_overrides_apply(tmp_path, run_cli):
    f = tmp_path / "stiff.toml"
    f.write_text("bending_stiffness = 4.93e9\n")
    base = json.loads(run_cli("modes", "--json").stdout)["modes"]
    stiff = json.loads(run_cli("modes", "--json", "--vehicle", str(f)).stdout)["modes"]
    pick = {m["name"]: m["frequency_hz"] for m in base}, {m["name"]: m["frequency_hz"] for m in stiff}
    assert pick[1]["carbody bending"] > pick[0]["carbody bending"] + 1.0


@pytest.mark.parametrize(("args", "message", "fresh_interpreter"), MISTAKES)
def test_user_mistake_prints_one_line_and_exits_non_zero(args, message, fresh_interpreter, run_cli, run_cli_process):
    out = (run_cli_process if fresh_interpreter else run_cli)(*args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("railride: error:") and message in lines[0]
    assert "Traceback" not in out.stderr


def test_bad_vehicle_file_names_the_unknown_key_and_the_bad_value(tmp_path, run_cli):
    f = tmp_path / "bad.json"
    f.write_text('{"wheel_radius": 0.46}')
    out = run_cli("modes", "--vehicle", str(f))
    assert out.returncode == 2 and "wheel_radius" in out.stderr
    f.write_text('{"bogie_mass": -3200}')
    out = run_cli("modes", "--vehicle", str(f))
    assert out.returncode == 2 and "bogie_mass must be > 0" in out.stderr
