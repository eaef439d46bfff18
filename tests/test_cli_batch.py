"""``hhtsim batch`` and ``hhtsim sweep`` on the command line: bad arguments give one clear line
and exit 2 before any cluster starts."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time

import pytest
from batch_standins import write_demo_scenario

from hhtsim.cli import main


@pytest.fixture
def scenario(tmp_path):
    p = tmp_path / "one.toml"
    p.write_text('[inputs.a]\nfile = "a.bvh"\n')
    return p


def _one_line_error(capsys, *needles):
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err, err
    for n in needles:
        assert n in err, err
    return err


def test_no_scenarios_found(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert main(["batch", str(tmp_path / "empty"), "-o", str(tmp_path / "out")]) == 2
    _one_line_error(capsys, "no scenarios found", "empty")
    assert main(["batch", str(tmp_path / "nope"), "-o", str(tmp_path / "out")]) == 2
    _one_line_error(capsys, "nope: no such file or folder")
    (tmp_path / "x.bvh").write_text("")
    assert main(["batch", str(tmp_path / "x.bvh"), "-o", str(tmp_path / "out")]) == 2
    _one_line_error(capsys, "not a scenario file")
    assert not (tmp_path / "out").exists()  # nothing made before the inputs were checked


def _free_loopback_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_unreachable_scheduler_on_loopback(scenario, tmp_path, capsys):
    address = f"tcp://127.0.0.1:{_free_loopback_port()}"  # nothing listens there
    t0 = time.monotonic()
    rc = main(["batch", str(scenario), "--scheduler", address, "--connect-timeout", "1", "-o", str(tmp_path / "out"),
               "--cache", str(tmp_path / "cache")])
    assert rc == 2 and time.monotonic() - t0 < 15
    _one_line_error(capsys, f"--scheduler {address}: cannot connect within 1 s", "dask scheduler")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("extra, needle", [
    (["--scheduler", "127.0.0.1"], "--scheduler 127.0.0.1: use an address such as tcp://HOST:8786"),
    (["--scheduler", "tcp://127.0.0.1:8786", "--workers", "2"], "--workers applies to the local cluster"),
    (["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler needs --cache DIR (or $HHTSIM_CACHE), a folder every "
                                              "worker sees at the same path: without it each machine would use "
                                              "its own ~/.cache"),
    (["--workers", "0"], "argument --workers: 0: must be >= 1"),
    (["--memory-per-worker", "lots"], "--memory-per-worker lots: use a size such as 4GB"),
    (["--memory-per-worker", "1MB"], "at least 100MB per worker"),
    (["--render", "gif"], "argument --render: invalid choice"),
    (["--data", "/no/such/data"], "--data /no/such/data: no such folder"),
    (["--connect-timeout", "0"], "argument --connect-timeout: 0: must be > 0"),
    (["--lock-sliding", "--repair", "never"], "--lock-sliding needs a repair"),
])
def test_bad_arguments(scenario, tmp_path, capsys, monkeypatch, extra, needle):
    monkeypatch.delenv("HHTSIM_CACHE", raising=False)
    assert main(["batch", str(scenario), "-o", str(tmp_path / "out"), *extra]) == 2
    _one_line_error(capsys, needle)


def test_output_folder_of_an_earlier_batch_needs_resume(scenario, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.jsonl").write_text('{"scenario": "one"}\n')
    assert main(["batch", str(scenario), "-o", str(out)]) == 2
    _one_line_error(capsys, "holds the results of an earlier batch", "--resume")
    (tmp_path / "file").write_text("")
    assert main(["batch", str(scenario), "-o", str(tmp_path / "file")]) == 2
    _one_line_error(capsys, "is a file, not a folder")


def test_sweep_bad_arguments(scenario, tmp_path, capsys):
    assert main(["sweep", str(scenario), "-o", str(tmp_path / "s")]) == 2
    _one_line_error(capsys, "--grid")
    assert main(["sweep", str(tmp_path / "nope.toml"), "--grid", "a=1", "-o", str(tmp_path / "s")]) == 2
    _one_line_error(capsys, "BASE.toml", "no such file")
    assert main(["sweep", str(scenario), "--grid", "operations[0]gain=1", "-o", str(tmp_path / "s")]) == 2
    _one_line_error(capsys, "is not a path such as operations[0].gain")


@pytest.mark.parametrize("at_s", [0.3, 1.0, 3.0])
def test_ctrl_c_while_the_cluster_starts_prints_one_line(tmp_path, at_s):
    """A terminal's Ctrl-C goes to the whole process group, spawned workers included: at ~1 s
    the cluster is starting (workers importing), at ~3 s it runs or shuts down; at 0.3 s the
    command line is still importing. Either way:
    exit 130 and one line, no dask tracebacks from the client or the workers."""
    base = write_demo_scenario(tmp_path)
    env = dict(os.environ, HHTSIM_PROGRESS="0")
    t0 = time.monotonic()
    proc = subprocess.Popen(
        [sys.executable, "-m", "hhtsim", "batch", str(base), "-o", str(tmp_path / "out"), "--workers", "2",
         "--cache", str(tmp_path / "cache"), "--render", "none"],
        env=env, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        # as from a terminal, even when the tests run as a background job (SIGINT ignored)
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(max(0.0, t0 + at_s - time.monotonic()))
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "Traceback" not in err and len(err.strip().splitlines()) <= 2, err
    assert "hhtsim: interrupted" in err


def test_sweep_grid_file_values_resolve_like_the_base_files_own(tmp_path, monkeypatch, capsys):
    """`--grid inputs.arms.file=...` names files as the base scenario would (data root, then
    beside the base file), from any current folder and whatever -o is; errors name the base
    file and the --grid value, never a `<scenario>` placeholder."""
    from hhtsim.io.scenario import load_scenario

    base = write_demo_scenario(tmp_path / "project")
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path / "elsewhere")
    monkeypatch.delenv("HHTSIM_DATA", raising=False)
    out = tmp_path / "runs" / "sw17"
    assert main(["sweep", str(base), "--grid", "inputs.arms.file=dances/steps.bvh,dances/arms.bvh",
                 "-o", str(out)]) == 0
    capsys.readouterr()
    for name, want in [("steps", "steps.bvh"), ("arms", "arms.bvh")]:
        s = load_scenario(out / f"base__file=dances-{name}.bvh.toml")
        assert s.resolve_inputs()["arms"].resolve() == tmp_path / "project" / "dances" / want

    rc = main(["sweep", str(base), "--grid", "inputs.arms.file=dances/arms.bvh,dances/nope.bvh",
               "-o", str(tmp_path / "sw18")])
    assert rc == 2
    err = _one_line_error(capsys, f"--grid inputs.arms.file=dances/nope.bvh: {base}: [inputs.arms] file "
                                  f"'dances/nope.bvh' not found",
                          str(tmp_path / "project" / "dances" / "nope.bvh"))
    assert "<scenario>" not in err
    assert not (tmp_path / "sw18").exists()  # made for the sweep, removed after the error
    assert main(["sweep", str(base), "--grid", "inputs.arms.file=3", "-o", str(tmp_path / "sw18")]) == 2
    _one_line_error(capsys, f"--grid inputs.arms.file=3: {base}: [inputs.arms] file = 3 must be")


def test_sweep_grid_file_values_under_the_data_root_are_kept_as_written(tmp_path, capsys):
    base = write_demo_scenario(tmp_path)
    data = tmp_path / "data"
    (data / "more").mkdir(parents=True)
    (data / "more" / "arms.bvh").write_bytes((tmp_path / "dances" / "arms.bvh").read_bytes())
    out = tmp_path / "sw"
    assert main(["sweep", str(base), "--grid", "inputs.arms.file=more/arms.bvh", "--data", str(data),
                 "-o", str(out)]) == 0
    (written,) = out.glob("*.toml")
    assert 'file = "more/arms.bvh"' in written.read_text()
