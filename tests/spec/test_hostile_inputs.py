"""Hostile or odd spec files (issue 9, failures 3 and 5): every one exits 2 with one paragraph on stderr that
names the file and the field, never a traceback, and never reads, expands or runs without bound."""

import os
import resource
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from pfnav.cli import app
from tests.specs import POINT_MASS

SPEC = POINT_MASS + """initial: {x: 1.0, v: 0.0}
sim: {t_final: 1.0, dt: 0.01}
"""


MAX_CONFIG_BYTES = 2 * 1024 * 1024  # the documented limits (README, "Input limits")
MAX_EXTENDS_DEPTH = 32


def invoke(*args):
    return CliRunner().invoke(app, [str(a) for a in args])


def assert_bad_input(result, *fragments):
    """Exit 2, one paragraph on stderr (the file, the field), nothing on stdout, no traceback."""
    assert result.exit_code == 2, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    message = result.stderr
    assert message.startswith("error: ") and message.count("\n") == 1, message
    assert "Traceback" not in result.output
    for fragment in fragments:
        assert fragment in message, message
    return message


MEMORY_LIMIT = 1536 * 1024 * 1024  # address space of the CLI process; `pfnav validate` peaks near 0.35 GB


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def run_cli(*args, timeout=60):
    """The CLI in a fresh process with a memory and a time limit, so that an input that would read or expand
    without bound fails this test instead of exhausting the machine."""
    return subprocess.run([sys.executable, "-m", "pfnav.cli", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, check=False, preexec_fn=_limit_memory)


def assert_bad_input_process(result, *fragments):
    assert result.returncode == 2, result.stderr[-2000:]
    assert result.stderr.startswith("error: ") and result.stderr.count("\n") == 1, result.stderr[-2000:]
    assert "Traceback" not in result.stderr and not result.stdout
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr
    return result.stderr


def test_random_bytes_are_not_utf8(tmp_path):
    config = tmp_path / "noise.yaml"
    config.write_bytes(b"a: " + bytes([0xFF, 0xFE]) + os.urandom(2000))
    assert_bad_input(invoke("validate", config), str(config), "not UTF-8")
    assert_bad_input(invoke("run", config, "--out", tmp_path / "out"), str(config), "not UTF-8")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("seed", range(5))
def test_any_random_bytes_exit_2(tmp_path, seed):
    import random

    config = tmp_path / "noise.yaml"
    config.write_bytes(random.Random(seed).randbytes(2000))
    assert_bad_input(invoke("validate", config), str(config))


def test_extends_dev_zero_is_refused_without_reading(write_yaml):
    config = write_yaml("exp.yaml", "extends: /dev/zero\n" + SPEC)
    assert_bad_input_process(run_cli("validate", config), "/dev/zero", "regular")


def test_a_directory_as_config_is_refused(tmp_path):
    assert_bad_input(invoke("validate", tmp_path), str(tmp_path), "regular")


def test_a_50_mb_mapping_is_refused_by_the_size_limit(tmp_path):
    config = tmp_path / "huge.yaml"
    with open(config, "w") as handle:
        line = "".join(f"key_{i}: {i}\n" for i in range(1000))
        while handle.tell() < 50_000_000:
            handle.write(line)
    assert_bad_input_process(run_cli("validate", config), str(config), f"{MAX_CONFIG_BYTES:,}")


def test_the_size_limit_covers_the_extends_chain(tmp_path, write_yaml):
    """Two bases under the limit each but over it together: the chain is refused."""
    filler = "# " + "x" * 98 + "\n"
    count = MAX_CONFIG_BYTES // len(filler) * 2 // 3
    write_yaml("base_a.yaml", filler * count + SPEC)
    write_yaml("base_b.yaml", "extends: base_a.yaml\n" + filler * count)
    config = write_yaml("exp.yaml", "extends: base_b.yaml\n")
    assert_bad_input(invoke("validate", config), "base_a.yaml", f"{MAX_CONFIG_BYTES:,}")


def test_alias_bomb_fails_fast_and_small(write_yaml):
    """12 levels of 10 aliases each would expand to 10^12 nodes (main: minutes and GBs building the error)."""
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for level in range(1, 13):
        previous = f"*a{level - 1}"
        lines.append(f"a{level}: &a{level} [{', '.join([previous] * 10)}]")
    config = write_yaml("bomb.yaml", SPEC + "bombs:\n" + "\n".join("  " + line for line in lines)
                        + "\ndescription: *a12\n")
    message = assert_bad_input_process(run_cli("validate", config), str(config), "alias")
    assert len(message) < 1000


def test_alias_bomb_in_an_override(write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    bomb = "[" + ", ".join(["&a [x, x, x, x, x, x, x, x, x, x]"] + ["*a"] * 9) + "]"
    nested = bomb
    for level in range(7):
        nested = f"[&l{level} {nested}, " + ", ".join([f"*l{level}"] * 9) + "]"
    assert_bad_input_process(run_cli("validate", config, "--set", f"description={nested}"), "description", "alias")


def test_recursive_alias_is_refused(write_yaml):
    config = write_yaml("exp.yaml", SPEC + "description: &loop [1, *loop]\n")
    assert_bad_input_process(run_cli("validate", config), str(config), "recursive")


def test_huge_values_are_described_briefly(write_yaml):
    """The error message of a wrong-typed big value stays one short paragraph."""
    items = ", ".join(str(i) for i in range(5_000))
    config = write_yaml("exp.yaml", SPEC + f"description: [{items}]\n")
    message = assert_bad_input_process(run_cli("validate", config), "`description`")
    assert len(message) < 600


def test_extends_1200_deep_is_a_clear_error(tmp_path, write_yaml):
    write_yaml("base0.yaml", SPEC)
    for level in range(1, 1201):
        write_yaml(f"base{level}.yaml", f"extends: base{level - 1}.yaml\n")
    result = invoke("validate", tmp_path / "base1200.yaml")
    assert_bad_input(result, "base1200.yaml", "`extends`", f"more than {MAX_EXTENDS_DEPTH} files")


def test_a_long_but_allowed_extends_chain_still_merges(tmp_path, write_yaml):
    write_yaml("base0.yaml", SPEC)
    for level in range(1, MAX_EXTENDS_DEPTH):
        write_yaml(f"base{level}.yaml", f"extends: base{level - 1}.yaml\nsim: {{t_final: {level}.0}}\n")
    result = invoke("validate", tmp_path / f"base{MAX_EXTENDS_DEPTH - 1}.yaml")
    assert result.exit_code == 0, result.output


@pytest.mark.parametrize(
    "override, field",
    [
        ("initial.x=.nan", "`initial.x`"),
        ("initial.x=.inf", "`initial.x`"),
        ("sim.t_final=.inf", "`sim.t_final`"),
        ("sim.dt=.nan", "`sim.dt`"),
        ("controller.goal=[.inf]", "`controller.goal[0]`"),
        ("controller.terms[0].kp=.nan", "`controller.terms[0].kp`"),
        ("controller.terms[0].kd=-.inf", "`controller.terms[0].kd`"),
        ("sweep={grid: {initial.x: [1.0, .nan, 0.5]}}", "`sweep.grid.initial.x[1]`"),
        ('sweep={zip: {"controller.terms[0].kp": [1.0, .inf]}}', "`sweep.zip.controller.terms[0].kp[1]`"),
        ("sweep={random: {n: 3, parameters: {initial.x: {low: 0.0, high: .inf}}}}",
         "`sweep.random.parameters.initial.x.high`"),
    ],
)
def test_non_finite_numbers_are_rejected(tmp_path, write_yaml, override, field):
    config = write_yaml("exp.yaml", SPEC)
    assert_bad_input(invoke("run", config, "--out", tmp_path / "out", "--set", override), str(config), field)
    assert not (tmp_path / "out" / "exp").exists()


def test_non_finite_in_the_file_names_the_field(write_yaml):
    config = write_yaml("exp.yaml", SPEC.replace("initial: {x: 1.0, v: 0.0}", "initial: {x: .nan, v: 0.0}"))
    assert_bad_input(invoke("validate", config), str(config), "`initial.x`", "NaN")


def test_an_infinite_sensor_range_is_still_allowed(configs):
    """Infinity stays valid where a field opts in (a sensor that sees arbitrarily far)."""
    result = invoke("validate", configs / "attractor_dynamics/fig7_nlad_approach.yaml")
    assert result.exit_code == 0, result.output


@pytest.mark.parametrize(
    "override, fragments",
    [
        ("sim.dt=1e-300", ["`sim`", "would take 1e+300 steps", "at most 10,000,000"]),
        ("sim.t_final=1e300", ["`sim`", "would take 1e+302 steps"]),
        ("sim={t_final: 20000.0, dt: 0.001}", ["`sim`", "would take 2e+07 steps"]),
    ],
)
def test_runs_that_would_take_forever_are_refused(tmp_path, write_yaml, override, fragments):
    config = write_yaml("exp.yaml", SPEC)
    assert_bad_input(invoke("validate", config, "--set", override), str(config), *fragments)


def test_recorded_samples_are_bounded(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    result = invoke("validate", config, "--set", "sim={t_final: 5000.0, dt: 0.001}")
    assert_bad_input(result, "`sim`", "samples per point", "record_dt")
    assert invoke("validate", config, "--set", "sim={t_final: 5000.0, dt: 0.001, record_dt: 0.1}").exit_code == 0


def test_a_guide_naming_a_column_never_drawn_is_rejected(write_yaml):
    figure = "figures:\n  - {type: response_phase, id: figA, guides: {typo: 0}}\n"
    message = assert_bad_input(invoke("validate", write_yaml("exp.yaml", SPEC + figure)), "`figures[0]`", "'typo'")
    assert "draw nothing" in message


def test_a_figure_column_the_run_never_writes_is_rejected(write_yaml):
    figure = "figures:\n  - {type: response_phase, id: figA, states: [x, vv], guides: {vv: 0}}\n"
    assert_bad_input(invoke("validate", write_yaml("exp.yaml", SPEC + figure)), "figA", "['vv']")
    good = "figures:\n  - {type: response_phase, id: figA, guides: {v: -0.2, x: 0.0}}\n"
    assert invoke("validate", write_yaml("good.yaml", SPEC + good)).exit_code == 0


def test_a_sweep_cannot_ask_for_endless_work(write_yaml):
    """A two-line sweep of 10^9 random points (or 10^5 points of 10^6 steps) is refused before expanding."""
    config = write_yaml("exp.yaml", SPEC)
    huge = "sweep={random: {n: 1000000000, parameters: {initial.x: {low: 0.0, high: 1.0}}}}"
    assert_bad_input(invoke("validate", config, "--set", huge), "`sweep` has 1,000,000,000 points")
    long = "sweep={random: {n: 100000, parameters: {initial.x: {low: 0.0, high: 1.0}}}}"
    assert_bad_input(invoke("validate", config, "--set", long, "--set", "sim.t_final=1000.0",
                            "--set", "sim.dt=0.001", "--set", "sim.record_dt=0.1"), "`sweep` of 100,000 points",
                     "would take 1e+11 steps")


def test_a_long_file_name_in_extends_is_bad_input(write_yaml):
    config = write_yaml("exp.yaml", "extends: " + "y" * 5000 + ".yaml\n" + SPEC)
    assert_bad_input(invoke("validate", config), "`extends`", "too long")


def test_one_long_string_aliased_many_times_is_refused(write_yaml):
    """Few nodes, but 400 copies of a 100 kB string would be 40 MB in config.yaml and the spec hash."""
    copies = ", ".join(["*s"] * 400)
    text = SPEC + 'long: &s "' + "x" * 100_000 + f'"\nsweep:\n  grid:\n    description: [{copies}]\n'
    assert_bad_input_process(run_cli("validate", write_yaml("exp.yaml", text)), "alias", "characters")


def test_a_sweep_figure_on_a_single_run_is_bad_input(tmp_path, write_yaml):
    figure = "figures:\n  - {type: sweep_overlay, id: f, parameter: initial.x}\n"
    result = invoke("run", write_yaml("exp.yaml", SPEC + figure), "--out", tmp_path)
    assert_bad_input(result, "figure `f`", "sweep.csv", "does not write")
