"""Scenario files: loading, strict keys, IMF selections, paths, TOML round trip."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from hhtsim.errors import ScenarioError
from hhtsim.io.scenario import (
    ImfSpec,
    load_scenario,
    scenario_from_dict,
    scenario_toml,
    write_scenario,
)

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"

FULL = """
description = "a full scenario"

[inputs.salsa]
file = "cmu/60_01_scaled.bvh"
span = [0.1, 0.9]
max_duration_s = 8.0
beats = { joints = "feet", tempo_range_bpm = [120, 240] }

[inputs.perfume]
file = "perfume/aachan.bvh"
start_s = 5.0
duration_s = 10.0
rest_frame = "drop"
joint_map = { LeftHip = "lThigh" }

[align]
length = "loop"
beats = true
crossfade_s = 0.4

[decomposition]
method = "na-memd"
seed = 3
noise_ratio = 0.08
options = { stop = "fixed", n_sifts = 8 }

[[operations]]
op = "replace"
from = "perfume"
joints = "upper"
imfs = { first = 1, last = -2 }

[[operations]]
op = "gain"
gain = 1.5
imfs = { fastest = 2 }

[[operations]]
op = "paste"
from = "perfume"
span = [0.25, 0.5]
imfs = { min_hz = 1.0 }

[output]
skeleton = "salsa"
fps = 40

[check]
max_skate_mm = 5.0
[check.weights]
skate = 1.0
"""


GAIN = "op = \"gain\"\ngain = 1.5"
REPLACE = "imfs = { first = 1, last = -2 }"


def _write(tmp_path, text, name="s.toml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_full_scenario_loads_into_frozen_dataclasses(tmp_path):
    sc = load_scenario(_write(tmp_path, FULL))
    assert sc.name == "s" and sc.description == "a full scenario"
    assert list(sc.inputs) == ["salsa", "perfume"]
    salsa, perfume = sc.inputs["salsa"], sc.inputs["perfume"]
    assert salsa.span == (0.1, 0.9) and salsa.max_duration_s == 8.0
    assert dict(salsa.beats) == {"joints": "feet", "tempo_range_bpm": (120.0, 240.0), "source": "motion"}
    assert perfume.rest_frame == "drop" and perfume.start_s == 5.0 and perfume.duration_s == 10.0
    assert dict(perfume.joint_map) == {"LeftHip": "lThigh"}
    assert sc.align.length == "loop" and sc.align.beats and sc.align.crossfade_s == 0.4
    assert sc.decomposition.method_options() == {"seed": 3, "noise_ratio": 0.08, "stop": "fixed", "n_sifts": 8}
    assert [op.op for op in sc.operations] == ["replace", "gain", "paste"]
    assert sc.operations[0].get("imfs") == ImfSpec("range", first=1, last=-2)
    assert sc.operations[1].get("imfs") == ImfSpec("fastest", count=2)
    assert sc.operations[2].get("imfs") == ImfSpec("band", min_hz=1.0)
    assert sc.output.skeleton == "salsa" and sc.base == "salsa" and sc.output.fps == 40.0
    assert sc.output.lock_plants == "auto" and sc.output.keep_root_trend is False
    assert sc.output.separate_arms is False
    assert sc.check["max_skate_mm"] == 5.0 and sc.check["weights"]["skate"] == 1.0
    with pytest.raises(AttributeError):
        sc.align.length = "crop"  # frozen


@pytest.mark.parametrize(
    "edit, needles",
    [
        (("[align]\n", "[align]\nlenght = 'crop'\n"), ["[align]", "'lenght'", "did you mean 'length'", "valid keys: enabled, length"]),
        (("[output]\n", "[outptu]\n"), ["unknown key 'outptu'", "valid keys: description, inputs"]),
        (("max_duration_s = 8.0", "max_duraton_s = 8.0"), ["[inputs.salsa]", "max_duraton_s", "max_duration_s"]),
        (("op = \"gain\"\ngain = 1.5", "op = \"gain\"\ngian = 1.5"), ["operations[1] (gain)", "'gian'", "valid keys: op, label"]),
        (("op = \"gain\"", "op = \"gains\""), ["operations[1]", "must be one of gain, drop"]),
        (("from = \"perfume\"\njoints", "from = \"nobody\"\njoints"), ["from = 'nobody' names no input", "salsa, perfume"]),
        (("skeleton = \"salsa\"", "skeleton = \"tango\""), ["[output]", "names no input"]),
        (("imfs = { fastest = 2 }", "imfs = 0"), ["IMF numbers start at 1"]),
        (("imfs = { fastest = 2 }", "imfs = { fast = 2 }"), ["imfs = {'fast': 2}", "{fastest = 2}"]),
        (("span = [0.1, 0.9]", "span = [0.9, 0.1]"), ["span", "first fraction must be below"]),
        (("fps = 40", "fps = -40"), ["[output] fps = -40", "must be > 0"]),
        (("fps = 40", "fps = 40\nlock_plants = \"yes\""), ["[output] lock_plants = 'yes'", "must be \"auto\", true or false"]),
        (("fps = 40", "fps = 40\nlock_plants = 1"), ["[output] lock_plants = 1", "must be \"auto\", true or false"]),
        (("fps = 40", "fps = 40\nkeep_root_trend = \"yes\""), ["[output] keep_root_trend = 'yes'", "must be true or false"]),
        (("fps = 40", "fps = 40\nseparate_arms = 1"), ["[output] separate_arms = 1", "must be true or false"]),
        (("length = \"loop\"", "length = \"repeat\""), ["length = 'repeat'", "'crop', 'loop', 'stretch'"]),
        (("tempo_range_bpm = [120, 240]", "tempo_range_bpm = 120"), ["[inputs.salsa.beats]", "[low, high]"]),
        (("start_s = 5.0\nduration_s = 10.0", "start_s = 5.0\nduration_s = 10.0\nend_s = 20.0"), ["end_s or duration_s"]),
        # keyframes, per-group weights and windows
        ((GAIN, "op = \"gain\"\ngain = [[0.0, 1.0], [1.0]]"),
         ["[operations[1]] gain = [[0.0, 1.0], [1.0]]: keyframes must be at least two [time_s, value] pairs"]),
        ((GAIN, "op = \"gain\"\ngain = [[0.0, 1.0]]"), ["keyframes must be at least two"]),
        ((GAIN, "op = \"gain\"\ngain = [1.0, 2.0]"), ["keyframes must be at least two [time_s, value] pairs"]),
        ((GAIN, "op = \"gain\"\ngain = [[2.0, 1.0], [1.0, 1.5]]"),
         ["[operations[1]] gain: keyframe times must increase; 1 s comes after 2 s"]),
        ((GAIN, "op = \"gain\"\ngain = [[0.0, 1.0], [1.0, nan]]"), ["[operations[1]] gain[1] value = nan must be finite"]),
        ((GAIN, "op = \"gain\"\ngain = [[-1.0, 1.0], [1.0, 1.5]]"), ["gain[0] time = -1.0 must be >= 0.0"]),
        ((GAIN, "op = \"gain\"\ngain = [[0.0, 1.0], [1.0, 5000.0]]"), ["|gain| must be <= 1000"]),
        ((GAIN, "op = \"gain\"\ngain = { arms = 2.0 }"), ["gain = {'arms': 2.0} must be a number or keyframes",
                                                           "one operation per group, with joints"]),
        ((GAIN, "op = \"gain\"\ngain = 1.5\nfade_s = 0.5"), ["[operations[1]] fade_s fades a window in and out"]),
        ((REPLACE, REPLACE + "\ntrend = { arms = 2.0 }"), ["[operations[0]] trend.arms = 2.0 must be <= 1.0"]),
        ((REPLACE, REPLACE + "\ntrend = { arms = true }"), ["trend.arms = True must be a number or keyframes"]),
        ((REPLACE, REPLACE + "\ntrend = {}"), ["trend = {} names no joint group", "{ arms = 1.0, spine = 0.0 }"]),
        ((REPLACE, REPLACE + "\ntrend = \"arms\""), ["trend = 'arms' must be true, false, a number or keyframes",
                                                     "a table per joint group"]),
        ((REPLACE, REPLACE + "\nweight = { arms = [[0.0, 0.0], [1.0, 1.5]] }"), ["weight.arms[1] value = 1.5 must be <= 1.0"]),
        ((REPLACE, REPLACE + "\nweight = true"), ["weight = True must be a number or keyframes"]),
        ((REPLACE, REPLACE + "\nspan = [0.2, 0.4]\nstart_s = 1.0"), ["give either span = [a, b] or start_s / end_s"]),
    ],
)
def test_bad_values_and_unknown_keys_name_file_table_and_fix(tmp_path, edit, needles):
    old, new = edit
    assert old in FULL
    p = _write(tmp_path, FULL.replace(old, new, 1))
    with pytest.raises(ScenarioError) as err:
        load_scenario(p)
    msg = str(err.value)
    assert msg.startswith(str(p)), msg
    for n in needles:
        assert n in msg, msg


def test_toml_syntax_error_names_line(tmp_path):
    p = _write(tmp_path, "[inputs.a]\nfile = \"a.bvh\"\nspan = [0.1,\n]]\n")
    with pytest.raises(ScenarioError, match=r"s\.toml: invalid TOML: .*line 4"):
        load_scenario(p)


def test_missing_scenario_and_folder(tmp_path):
    with pytest.raises(ScenarioError, match="no such scenario file"):
        load_scenario(tmp_path / "nope.toml")
    with pytest.raises(ScenarioError, match="is a folder"):
        load_scenario(tmp_path)


def test_inputs_and_output_requirements():
    with pytest.raises(ScenarioError, match=r"needs an \[inputs.<name>\] table"):
        scenario_from_dict({"output": {}})
    with pytest.raises(ScenarioError, match="needs file ="):
        scenario_from_dict({"inputs": {"a": {"span": [0, 1]}}})
    with pytest.raises(ScenarioError, match="needs skeleton ="):
        scenario_from_dict({"inputs": {"a": {"file": "a.bvh"}, "b": {"file": "b.bvh"}}})
    one = scenario_from_dict({"inputs": {"a": {"file": "a.bvh"}}})
    assert one.base == "a" and one.operations == () and dict(one.check) == {}
    with pytest.raises(ScenarioError, match="enabled = false turns alignment off; remove beats"):
        scenario_from_dict({"inputs": {"a": {"file": "a.bvh"}}, "align": {"enabled": False, "beats": True}})
    with pytest.raises(ScenarioError, match="needs a window"):
        scenario_from_dict({"inputs": {"a": {"file": "a.bvh"}}, "operations": [{"op": "cut"}]})


@pytest.mark.parametrize(
    "value, spec",
    [
        ("all", ImfSpec("all")),
        (3, ImfSpec("index", indices=(3,))),
        ([1, 2, -1], ImfSpec("index", indices=(1, 2, -1))),
        ({"first": 2, "last": -2}, ImfSpec("range", first=2, last=-2)),
        ({"slowest": 3}, ImfSpec("slowest", count=3)),
        ({"max_hz": 1.0}, ImfSpec("band", max_hz=1.0)),
    ],
)
def test_imf_specs_parse_and_write_back(value, spec):
    got = ImfSpec.parse(value)
    assert got == spec
    assert ImfSpec.parse(got.to_toml()) == spec


def test_imf_spec_errors():
    for bad, needle in ((0, "start at 1"), ([], "selects no IMF"), ({"min_hz": 3, "max_hz": 1}, "below max_hz"),
                        ("fast", "use \"all\""), (1.5, "use \"all\"")):
        with pytest.raises(ScenarioError, match=needle):
            ImfSpec.parse(bad)


def test_toml_round_trip_of_to_dict(tmp_path):
    sc = load_scenario(_write(tmp_path, FULL))
    d = sc.to_dict()
    assert d == tomllib.loads(FULL)
    text = scenario_toml(d)
    assert tomllib.loads(text) == d
    d["operations"][1]["gain"] = 0.5  # what a sweep does
    out = write_scenario(d, tmp_path / "edited.toml")
    again = load_scenario(out)
    assert again.operations[1].get("gain") == 0.5
    assert again.to_dict() == d


def test_paths_resolve_under_data_root_then_scenario_folder(tmp_path, monkeypatch):
    data = tmp_path / "data"
    (data / "perfume").mkdir(parents=True)
    (data / "perfume" / "x.bvh").write_text("HIERARCHY\n")
    here = tmp_path / "scen"
    here.mkdir()
    (here / "local.bvh").write_text("HIERARCHY\n")
    sc = load_scenario(_write(here, '[inputs.a]\nfile = "perfume/x.bvh"\n[inputs.b]\nfile = "local.bvh"\n'
                                    '[output]\nskeleton = "a"\n'))
    monkeypatch.delenv("HHTSIM_DATA", raising=False)
    with pytest.raises(ScenarioError, match=r"\[inputs.a\] file 'perfume/x.bvh' not found .*--data or HHTSIM_DATA"):
        sc.resolve_inputs()
    got = sc.resolve_inputs(data)
    assert got == {"a": data / "perfume" / "x.bvh", "b": here / "local.bvh"}
    monkeypatch.setenv("HHTSIM_DATA", str(data))
    assert sc.resolve_inputs()["a"] == data / "perfume" / "x.bvh"
    # an edited copy written elsewhere still finds the scenario-relative file
    moved = tmp_path / "elsewhere"
    moved.mkdir()
    write_scenario(sc.to_dict(rebase_to=moved), moved / "copy.toml")
    assert load_scenario(moved / "copy.toml").resolve_inputs(data)["b"].resolve() == (here / "local.bvh").resolve()


def test_shipped_scenarios_load():
    files = sorted(SCENARIOS.glob("*.toml"))
    names = {p.stem for p in files}
    assert {"perfume_upper_on_salsa_steps", "perfume_with_salsa_trend", "salsa_with_perfume_trend",
            "perfume_trio_exchange", "exaggerate_fast_primitives", "identity"} <= names
    for p in files:
        sc = load_scenario(p)
        assert sc.description, p
        for spec in sc.inputs.values():  # named by their place in the data root
            assert not Path(spec.file).is_absolute() and "/" in spec.file, (p, spec.file)


def test_keyframes_per_group_weights_and_windows_load_and_write_back(tmp_path):
    from hhtsim.io.scenario import WeightSpec

    text = FULL.replace("imfs = { first = 1, last = -2 }", "imfs = { first = 1, last = -2 }\n"
                        "trend = { upper = 0.25, arms = 1.0 }\n"
                        "weight = [[0.0, 0.0], [2.0, 1.0], [8.0, 1.0], [9.0, 0.0]]\n"
                        "span = [0.1, 0.9]\nfade_s = 0.5", 1)
    text = text.replace("op = \"gain\"\ngain = 1.5", "op = \"gain\"\ngain = [[0.0, 1.0], [3.0, 1.5]]", 1)
    sc = load_scenario(_write(tmp_path, text))
    rep, gain = sc.operations[0], sc.operations[1]
    trend, weight = rep.get("trend"), rep.get("weight")
    assert isinstance(trend, WeightSpec) and trend.per_group and trend.groups == ("upper", "arms")
    assert trend.to_toml() == {"upper": 0.25, "arms": 1.0}
    assert not weight.per_group and weight.parts[0][1].times_s == (0.0, 2.0, 8.0, 9.0)
    assert weight.max_time_s() == 9.0 and weight.to_toml() == [[0.0, 0.0], [2.0, 1.0], [8.0, 1.0], [9.0, 0.0]]
    assert rep.get("span") == (0.1, 0.9) and rep.get("fade_s") == 0.5
    assert gain.get("gain").to_toml() == [[0.0, 1.0], [3.0, 1.5]]
    # plain values stay plain (other layers read them as numbers)
    plain = load_scenario(_write(tmp_path, FULL, "plain.toml"))
    assert plain.operations[1].get("gain") == 1.5 and isinstance(plain.operations[1].get("gain"), float)
    again = load_scenario(write_scenario(sc.to_dict(), tmp_path / "again.toml"))
    assert again.to_dict() == sc.to_dict() and again.operations[0].get("trend") == trend
