"""BVH reading and writing: real files, round trips, bvhio as an independent oracle, bad input."""

from __future__ import annotations

import os
import re
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

import hhtsim
from hhtsim import BVHError, ParameterError, read_bvh, write_bvh
from hhtsim.errors import HHTSimError
from hhtsim.io.bvh import bvh_text, parse_bvh_text

from conftest import real_bvh_params

bvhio = pytest.importorskip("bvhio")

TINY_NAMES = ("Hips", "Chest", "Arm")
TINY_CHANNELS = (
    ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"),
    ("Yrotation", "Xrotation", "Zrotation"),
    ("Xrotation", "Yrotation", "Zrotation"),
)
TINY_VALUES = np.array(
    [
        [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
        [10, 0, -5, 90, 0, 0, 0, 0, 0, 90, 0, 0],
        [0, 0, 0, 0, 0, 0, 90, 90, 0, 0, 0, 0],
        [0, 0, 0, 90, 90, 0, 0, 0, 0, 0, 90, 90],
    ],
    dtype=float,
)


@lru_cache(maxsize=None)
def _read(path: Path, mode: str = "auto") -> hhtsim.Motion:
    """Motions are immutable, so one read per (file, mode) is shared by the tests."""
    return read_bvh(path, position_channels=mode)


def _scan(text: str) -> dict:
    """What a simple regex scan of BVH text finds (independent of the parser)."""
    return {
        "names": re.findall(r"^\s*(?:ROOT|JOINT)\s+(\S+)", text, re.M),
        "channels": [
            tuple(m.group(2).split())
            for m in re.finditer(r"^\s*CHANNELS\s+(\d+)\s+(.*?)\s*$", text, re.M)
        ],
        "channel_counts": [int(n) for n in re.findall(r"^\s*CHANNELS\s+(\d+)", text, re.M)],
        "frames": int(re.search(r"^\s*Frames:\s*(\d+)", text, re.M).group(1)),
        "frame_time": float(re.search(r"^\s*Frame Time:\s*(\S+)", text, re.M).group(1)),
        "n_end_sites": len(re.findall(r"^\s*End\s+Site", text, re.M)),
    }


def _frame_lines(text: str) -> list[str]:
    lines = text.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.strip() == "MOTION")
    return [ln for ln in lines[k + 3:] if ln.strip()]


def _rel_close(a, b, rel: float = 1e-6) -> bool:
    """|a - b| <= rel * max(1, |a|) elementwise (absolute near zero, relative for big values)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= rel * np.maximum(1.0, np.abs(a))))


# --------------------------------------------------------------------------------------------
# The hand-written fixture
# --------------------------------------------------------------------------------------------


def test_tiny_fixture_layout(tiny_bvh):
    m = read_bvh(tiny_bvh, length_unit_m=0.01)
    sk = m.skeleton
    assert sk.joint_names == TINY_NAMES
    assert sk.channels == TINY_CHANNELS
    assert sk.parents.tolist() == [-1, 0, 1]
    np.testing.assert_array_equal(sk.offsets, [[0, 90, 0], [0, 10, 0], [20, 0, 0]])
    np.testing.assert_array_equal(sk.end_site_parents, [2])
    np.testing.assert_array_equal(sk.end_site_offsets, [[0, 0, 5]])
    assert sk.rotation_orders == ("ZXY", "YXZ", "XYZ")
    assert m.n_frames == 4
    assert m.fps == pytest.approx(25.0, rel=1e-12)
    np.testing.assert_array_equal(m.values, TINY_VALUES)
    assert sk.up_axis == "Y"
    assert sk.length_unit_m == 0.01
    # root channels are small next to the 90-unit OFFSET, so auto treats them as additive
    assert sk.position_replaces_offset.tolist() == [False, False, False]
    assert m.meta["source"] == str(tiny_bvh)
    assert not m.values.flags.writeable


def _variant(text: str, kind: str) -> str:
    if kind == "crlf":
        return text.replace("\n", "\r\n")
    if kind == "tabs":
        return re.sub(r"(?<=\S) (?=\S)", "\t", text)
    if kind == "scientific":
        def sci(m):
            return f"{float(m.group(0)):.6e}"
        head, motion = text.split("MOTION\n")
        frames, ftime, *rows = motion.splitlines()
        rows = [re.sub(r"-?\d+(?:\.\d+)?", sci, r) for r in rows]
        head = re.sub(r"(?<=OFFSET )(.*)", lambda m: re.sub(r"-?\d+(?:\.\d+)?", sci, m.group(1)), head)
        ftime = "Frame Time: 4E-2"
        return head + "MOTION\n" + "\n".join([frames, ftime, *rows]) + "\n"
    if kind == "messy":  # CRLF + tabs + runs of blanks + trailing blanks + BOM + trailing blank lines
        t = "\ufeff" + re.sub(r"(?<=\S) (?=\S)", " \t  ", text).replace("\n", "  \r\n")
        return t + "\r\n\r\n"
    raise AssertionError(kind)


@pytest.mark.parametrize("kind", ["crlf", "tabs", "scientific", "messy"])
def test_tiny_variants_parse_identically(tiny_bvh, tmp_path, kind):
    text = tiny_bvh.read_text()
    variant = _variant(text, kind)
    assert variant != text
    p = tmp_path / f"tiny_{kind}.bvh"
    p.write_bytes(variant.encode("utf-8"))
    ref = read_bvh(tiny_bvh, length_unit_m=0.01)
    got = read_bvh(p, length_unit_m=0.01)
    assert got.skeleton == ref.skeleton
    np.testing.assert_array_equal(got.values, ref.values)
    assert got.fps == ref.fps
    np.testing.assert_array_equal(
        hhtsim.forward_kinematics(got, end_sites=True), hhtsim.forward_kinematics(ref, end_sites=True)
    )


def test_parse_bvh_text_equals_read_bvh(tiny_bvh):
    ref = read_bvh(tiny_bvh, length_unit_m=0.01)
    got = parse_bvh_text(tiny_bvh.read_text(), tiny_bvh, length_unit_m=0.01)
    assert got.skeleton == ref.skeleton
    np.testing.assert_array_equal(got.values, ref.values)


def test_tiny_round_trip_is_exact_and_loads_in_bvhio(tiny_bvh, tmp_path):
    m = read_bvh(tiny_bvh, length_unit_m=0.01)
    out = write_bvh(m, tmp_path / "tiny_out.bvh")
    assert out == tmp_path / "tiny_out.bvh"
    back = read_bvh(out, length_unit_m=0.01)
    assert back.skeleton == m.skeleton
    np.testing.assert_array_equal(back.values, m.values)
    assert back.fps == m.fps
    assert _scan(out.read_text())["names"] == list(TINY_NAMES)
    b = bvhio.readAsBvh(str(out))
    layout = [j for j, _, _ in b.Root.layout()]
    assert [j.Name for j in layout] == list(TINY_NAMES)
    assert [tuple(j.Channels) for j in layout] == list(TINY_CHANNELS)
    assert b.FrameCount == 4 and len(b.Root.Keyframes) == 4
    assert b.FrameTime == pytest.approx(0.04)


# --------------------------------------------------------------------------------------------
# Every real file
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("path", real_bvh_params())
def test_real_file_loads_with_file_layout(path):
    raw = path.read_bytes().decode("latin-1")
    scan = _scan(raw)
    m = _read(path)
    sk = m.skeleton
    assert list(sk.joint_names) == scan["names"]
    assert [len(c) for c in sk.channels] == scan["channel_counts"]
    assert list(sk.channels) == scan["channels"]
    assert sk.end_site_parents.size == scan["n_end_sites"]
    assert m.n_frames == scan["frames"]  # every frame kept, frame 0 (T-pose or not) included
    assert m.values.shape == (scan["frames"], sum(scan["channel_counts"]))
    assert m.fps == pytest.approx(1.0 / scan["frame_time"], rel=1e-12)
    rows = _frame_lines(raw)
    assert len(rows) == scan["frames"]
    for k in (0, 1, len(rows) // 2, len(rows) - 1):
        np.testing.assert_array_equal(m.values[k], np.array(rows[k].split(), dtype=float))
    assert np.all(np.isfinite(m.values))


@pytest.mark.parametrize("path", real_bvh_params())
def test_real_round_trip(path, tmp_path):
    m = _read(path)
    before = path.stat().st_mtime_ns, path.stat().st_size
    out = write_bvh(m, tmp_path / path.name)
    assert out.resolve() != path.resolve()
    assert (path.stat().st_mtime_ns, path.stat().st_size) == before
    assert sorted(os.listdir(tmp_path)) == [path.name]  # no temporary file left behind

    back = read_bvh(out, length_unit_m=m.skeleton.length_unit_m)
    assert back.skeleton.same_layout(m.skeleton)
    assert back.n_frames == m.n_frames
    assert _rel_close(m.values, back.values)
    assert _rel_close(m.skeleton.offsets, back.skeleton.offsets)
    assert _rel_close(m.skeleton.end_site_offsets, back.skeleton.end_site_offsets)
    np.testing.assert_array_equal(m.skeleton.end_site_parents, back.skeleton.end_site_parents)
    np.testing.assert_array_equal(
        m.skeleton.position_replaces_offset, back.skeleton.position_replaces_offset
    )
    assert back.skeleton.up_axis == m.skeleton.up_axis
    assert back.fps == pytest.approx(m.fps, rel=1e-9)

    # the independent parser reads the written file with the same structure and numbers
    b = bvhio.readAsBvh(str(out))
    layout = [j for j, _, _ in b.Root.layout()]
    assert len(m.skeleton.roots) == 1
    assert [j.Name for j in layout] == list(m.skeleton.joint_names)
    assert [tuple(j.Channels) for j in layout] == list(m.skeleton.channels)
    assert b.FrameCount == m.n_frames
    assert all(len(j.Keyframes) == m.n_frames for j in layout)
    assert b.FrameTime == pytest.approx(1.0 / m.fps, rel=1e-9)
    # root position channels as bvhio parsed them (float32 inside bvhio)
    sk = m.skeleton
    r = sk.roots[0]
    if sk.has_position[r]:
        pos = np.array([list(k.Position) for k in layout[r].Keyframes])
        want = m.values[:, sk.position_columns[r]]
        assert np.allclose(pos, want, rtol=1e-6, atol=1e-6 * max(1.0, np.abs(want).max()))


# --------------------------------------------------------------------------------------------
# Writing: never the source, atomic, overwrite rules
# --------------------------------------------------------------------------------------------


def test_write_refuses_the_source_file(tiny_bvh, tmp_path):
    src = tmp_path / "src.bvh"
    src.write_bytes(tiny_bvh.read_bytes())
    m = read_bvh(src, length_unit_m=0.01)
    before = src.read_bytes()
    with pytest.raises(ParameterError, match=r"refusing to overwrite the input file"):
        write_bvh(m, src)
    # another spelling of the same file is still the source
    (tmp_path / "sub").mkdir()
    with pytest.raises(ParameterError, match=r"refusing to overwrite the input file"):
        write_bvh(m, tmp_path / "sub" / ".." / "src.bvh")
    with pytest.raises(ParameterError, match=r"refusing to overwrite the input file"):
        write_bvh(m, src, overwrite=True)
    assert src.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["src.bvh", "sub"]


def test_write_overwrite_flag(tiny_bvh, tmp_path):
    m = read_bvh(tiny_bvh, length_unit_m=0.01)
    dest = tmp_path / "out.bvh"
    dest.write_text("old")
    with pytest.raises(ParameterError, match=r"out\.bvh exists; pass overwrite=True"):
        write_bvh(m, dest, overwrite=False)
    assert dest.read_text() == "old"
    write_bvh(m, dest)
    assert dest.read_text() == bvh_text(m)


def test_write_is_atomic_on_failure(tiny_bvh, tmp_path, monkeypatch):
    m = read_bvh(tiny_bvh, length_unit_m=0.01)
    dest = tmp_path / "out.bvh"
    dest.write_text("old content")
    real_write = Path.write_bytes

    def half_then_fail(self, data):
        real_write(self, data[: len(data) // 2])
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(Path, "write_bytes", half_then_fail)
    with pytest.raises(OSError, match="No space left"):
        write_bvh(m, dest)
    monkeypatch.undo()
    assert dest.read_text() == "old content"  # the old file is untouched, never half-written
    assert [p.name for p in tmp_path.iterdir()] == ["out.bvh"]  # temp file removed


def test_write_into_missing_folder(tiny_bvh, tmp_path):
    m = read_bvh(tiny_bvh, length_unit_m=0.01)
    with pytest.raises(HHTSimError, match=r"does not exist"):
        write_bvh(m, tmp_path / "nope" / "out.bvh")


def test_write_needs_a_motion(tmp_path):
    with pytest.raises(ParameterError, match=r"write_bvh needs a Motion, got ndarray"):
        write_bvh(np.zeros((2, 3)), tmp_path / "x.bvh")


# --------------------------------------------------------------------------------------------
# Malformed input: BVHError naming the file, the line and what was expected
# --------------------------------------------------------------------------------------------


def _edit(text: str, line: int, new: str | None) -> str:
    """Replace (or with None delete) 1-based ``line`` of ``text``."""
    lines = text.split("\n")
    if new is None:
        del lines[line - 1]
    else:
        lines[line - 1] = new
    return "\n".join(lines)


def _tiny_lines(tiny_bvh) -> str:
    text = tiny_bvh.read_text()
    # guard the line numbers the cases below rely on
    lines = text.split("\n")
    assert lines[5].strip() == "JOINT Chest" and lines[6].strip() == "{"
    assert lines[7].strip() == "OFFSET 0 10 0" and lines[9].strip() == "JOINT Arm"
    assert lines[12].strip().startswith("CHANNELS 3 Xrotation")
    assert lines[19] == "}" and lines[20] == "MOTION"
    assert lines[21] == "Frames: 4" and lines[22] == "Frame Time: 0.04"
    assert lines[24].startswith("10 0 -5 90")
    return text


def _cases(t: str) -> dict:
    row1 = t.split("\n")[24]
    return {
        # motion section
        "truncated_motion": (_edit(t, 27, None), r"bad\.bvh:27: motion is truncated: 'Frames: 4' but only 3"),
        "truncated_line": (
            _edit(t, 27, "0 0 0 90 90 0"),
            r"bad\.bvh:27: frame 3 has 6 values; the hierarchy declares 12 channels",
        ),
        "extra_float": (_edit(t, 25, row1 + " 7"), r"bad\.bvh:25: frame 1 has 13 values; .* declares 12"),
        "too_many_frames": (
            _edit(t, 22, "Frames: 3"),
            r"bad\.bvh:27: 'Frames: 3' but 4 frame lines follow; fix the Frames: count",
        ),
        "blank_line_between_frames": (
            _edit(t, 25, "\n" + row1), r"bad\.bvh:25: blank line inside the frame data"
        ),
        "frame_line_emptied": (_edit(t, 25, ""), r"bad\.bvh:25: frame 1 has 0 values"),
        "word_in_frame": (
            _edit(t, 26, "0 0 0 0 0 0 90 ninety 0 0 0 0"),
            r"bad\.bvh:26: frame 2 holds 'ninety', which is not a number",
        ),
        "nan_value": (
            _edit(t, 25, row1.replace("90", "nan", 1)),
            r"bad\.bvh:25: frame 1 channel 3 is 'nan'; values must be finite",
        ),
        "inf_value": (
            _edit(t, 26, "0 0 0 0 0 0 90 -inf 0 0 0 0"),
            r"bad\.bvh:26: frame 2 channel 7 is '-inf'; values must be finite",
        ),
        "inf_offset": (
            _edit(t, 8, "\t\tOFFSET 0 inf 0"),
            r"bad\.bvh:8: OFFSET of Chest must be finite, found 'inf'",
        ),
        "nan_offset": (
            _edit(t, 16, "\t\t\t\tOFFSET 0 0 NaN"),
            r"bad\.bvh:16: OFFSET of End Site of Arm must be finite, found 'NaN'",
        ),
        "frame_time_zero": (_edit(t, 23, "Frame Time: 0"), r"bad\.bvh:23: Frame Time: must be > 0 seconds, found '0'"),
        "frame_time_negative": (
            _edit(t, 23, "Frame Time: -0.04"),
            r"bad\.bvh:23: Frame Time: must be > 0 seconds, found '-0\.04'",
        ),
        "frame_time_nan": (_edit(t, 23, "Frame Time: nan"), r"bad\.bvh:23: Frame Time: must be > 0 seconds, found 'nan'"),
        "frame_time_word": (_edit(t, 23, "Frame Time: fast"), r"bad\.bvh:23: Frame Time: must be a number, found 'fast'"),
        "frame_time_missing": (
            _edit(t, 23, None),
            r"bad\.bvh:23: expected 'Frame Time: <seconds>', found '0 0 0 0",
        ),
        "frames_word": (_edit(t, 22, "Frames: four"), r"bad\.bvh:22: Frames: must be a whole number, found 'four'"),
        "frames_negative": (_edit(t, 22, "Frames: -4"), r"bad\.bvh:22: Frames: must be >= 0, found -4"),
        "frames_missing": (_edit(t, 22, None), r"bad\.bvh:22: expected 'Frames: <count>', found 'Frame Time: 0\.04'"),
        "ends_after_motion": (
            "\n".join(t.split("\n")[:21]) + "\n",
            r"bad\.bvh:21: file ends before 'Frames:'",
        ),
        # hierarchy
        "unknown_channel": (
            _edit(t, 13, "\t\t\tCHANNELS 3 Wrotation Yrotation Zrotation"),
            r"bad\.bvh:13: unknown channel 'Wrotation' on joint Arm; expected one of Xposition",
        ),
        "two_rotation_channels": (
            _edit(t, 13, "\t\t\tCHANNELS 2 Xrotation Yrotation"),
            r"bad\.bvh:13: joint Arm has 2 rotation channels; expected 0 or all 3",
        ),
        "repeated_channel": (
            _edit(t, 13, "\t\t\tCHANNELS 3 Xrotation Xrotation Zrotation"),
            r"bad\.bvh:13: channel Xrotation appears twice on joint Arm",
        ),
        "bad_channel_count": (
            _edit(t, 13, "\t\t\tCHANNELS 9 Xrotation Yrotation Zrotation"),
            r"bad\.bvh:13: CHANNELS count of Arm must be 0\.\.6, found 9",
        ),
        "missing_closing_brace": (_edit(t, 20, None), r"bad\.bvh:20: hierarchy ends inside joint Hips; expected '\}'"),
        "missing_opening_brace": (_edit(t, 7, None), r"bad\.bvh:7: expected '\{', found 'OFFSET'"),
        "missing_offset": (_edit(t, 8, None), r"bad\.bvh:8: expected 'OFFSET', found 'CHANNELS'"),
        "short_offset": (
            _edit(t, 8, "\t\tOFFSET 0 10"),
            r"bad\.bvh:9: expected a number for OFFSET of Chest, found 'CHANNELS'",
        ),
        "joint_without_name": (_edit(t, 10, "\t\tJOINT"), r"bad\.bvh:10: JOINT has no name; expected 'JOINT <name>'"),
        "root_without_name": (_edit(t, 2, "ROOT"), r"bad\.bvh:2: ROOT has no name; expected 'ROOT <name>'"),
        "duplicate_name": (_edit(t, 10, "\t\tJOINT Chest"), r"bad\.bvh:10: joint name 'Chest' is used twice"),
        "stray_word": (_edit(t, 14, "\t\t\tEnd Sight"), r"bad\.bvh:14: expected 'Site', found 'Sight'"),
        "unexpected_keyword": (
            _edit(t, 14, "\t\t\tLeaf Site"),
            r"bad\.bvh:14: unexpected 'Leaf' in joint Arm; expected JOINT, End Site or '\}'",
        ),
        "no_hierarchy_keyword": (_edit(t, 1, "HIERARCHIE"), r"bad\.bvh:1: expected 'HIERARCHY', found 'HIERARCHIE'"),
        "missing_motion_keyword": (
            _edit(t, 21, None),
            r"bad\.bvh:21: expected 'ROOT' or 'MOTION', found 'Frames:'",
        ),
        "no_motion_section": (
            "\n".join(t.split("\n")[:20]) + "\n",
            r"bad\.bvh:20: no MOTION section after the hierarchy",
        ),
        "no_root": ("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.04\n", r"bad\.bvh:2: hierarchy has no ROOT joint"),
        "junk_after_hierarchy": (
            _edit(t, 20, "} }"),
            r"bad\.bvh:20: expected 'ROOT' or 'MOTION', found '\}'",
        ),
        # not a BVH file at all
        "empty": ("", r"bad\.bvh:1: file is empty; expected a BVH file starting with 'HIERARCHY'"),
        "whitespace_only": (" \n\t\r\n", r"bad\.bvh:1: file is empty"),
        "plain_text": ("hello world\n", r"bad\.bvh:1: expected 'HIERARCHY', found 'hello'"),
    }


BAD_CASES = list(_cases("\n".join(["x"] * 30)).keys())


@pytest.mark.parametrize("case", BAD_CASES)
def test_malformed_raises_bvherror_with_file_and_line(tiny_bvh, tmp_path, case):
    text, pattern = _cases(_tiny_lines(tiny_bvh))[case]
    p = tmp_path / "bad.bvh"
    p.write_text(text)
    with pytest.raises(BVHError, match=pattern) as info:
        read_bvh(p)
    err = info.value
    assert err.path == str(p)
    assert isinstance(err.line, int) and str(err).startswith(f"{p}:{err.line}: ")
    assert isinstance(err, ValueError) and isinstance(err, HHTSimError)


@pytest.mark.parametrize(
    "data, pattern",
    [
        (bytes(range(256)) * 4, r"bad\.bvh:1: file is binary \(contains NUL bytes\)"),
        (b"HIERARCHY\nROOT Hips\n{\n\x00\x01\x02", r"bad\.bvh:4: file is binary"),
        (b"HIERARCHY\nROOT \xff\xfe\n\x01\x02\x03garbage", r"bad\.bvh:3: file is not text \(control bytes found\)"),
    ],
    ids=["all-bytes", "nul-on-line-4", "control-bytes"],
)
def test_binary_garbage(tmp_path, data, pattern):
    p = tmp_path / "bad.bvh"
    p.write_bytes(data)
    with pytest.raises(BVHError, match=pattern):
        read_bvh(p)


def test_crlf_errors_count_lines_like_lf(tiny_bvh, tmp_path):
    text = _edit(_tiny_lines(tiny_bvh), 25, "10 0 -5 90 0 0 0 0 0 90 0 0 7").replace("\n", "\r\n")
    p = tmp_path / "bad.bvh"
    p.write_bytes(text.encode())
    with pytest.raises(BVHError, match=r"bad\.bvh:25: frame 1 has 13 values"):
        read_bvh(p)


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(BVHError, match=r"nothere\.bvh: no such file"):
        read_bvh(tmp_path / "nothere.bvh")
    with pytest.raises(BVHError, match=r"is a directory, not a BVH file"):
        read_bvh(tmp_path)


def test_parse_text_without_path_names_bvh_placeholder(tiny_bvh):
    text = _edit(_tiny_lines(tiny_bvh), 13, "\t\t\tCHANNELS 3 Wrotation Yrotation Zrotation")
    with pytest.raises(BVHError, match=r"^<bvh>:13: unknown channel 'Wrotation'"):
        parse_bvh_text(text)


def test_bad_position_channels_argument(tiny_bvh):
    with pytest.raises(ParameterError, match=r"position_channels='sum' must be 'auto', 'add' or 'replace'"):
        read_bvh(tiny_bvh, position_channels="sum")


def test_zero_frames_is_valid(tiny_bvh, tmp_path):
    t = _tiny_lines(tiny_bvh)
    text = "\n".join(t.split("\n")[:21] + ["Frames: 0", "Frame Time: 0.04"]) + "\n"
    p = tmp_path / "empty_motion.bvh"
    p.write_text(text)
    m = read_bvh(p, length_unit_m=0.01)
    assert m.values.shape == (0, 12)
    assert m.skeleton.joint_names == TINY_NAMES


def test_channel_names_in_any_case(tmp_path, tiny_bvh):
    text = tiny_bvh.read_text()
    shouted = text.replace("Xrotation", "XROTATION").replace("Yposition", "yposition")
    path = tmp_path / "case.bvh"
    path.write_text(shouted)
    a, b = hhtsim.read_bvh(tiny_bvh), hhtsim.read_bvh(path)
    assert b.skeleton.channels == a.skeleton.channels
    np.testing.assert_array_equal(b.values, a.values)


def test_write_over_an_existing_file_when_the_source_is_no_path(tmp_path):
    """A motion made in memory (meta["source"] is a label such as "hhtsim demo") may replace
    an existing file."""
    import hhtsim

    m = hhtsim.demo_motion(seconds=0.5)
    assert m.meta["source"] == "hhtsim demo"
    dest = tmp_path / "demo.bvh"
    dest.write_text("old")
    write_bvh(m, dest)
    assert read_bvh(dest).n_frames == m.n_frames


def test_keep_parsed_returns_the_same_motion_for_the_same_file_content(tmp_path):
    """A batch worker keeps its dances parsed (hhtsim.io.bvh.keep_parsed): the same path and bytes
    give the same (immutable) Motion; changed bytes are parsed anew; off, every read parses."""
    from hhtsim.io import bvh
    from hhtsim.motion.demo import demo_motion

    path = tmp_path / "a.bvh"
    write_bvh(demo_motion(1.0, seed=1), path)
    try:
        bvh.keep_parsed(2)
        first = read_bvh(path)
        assert read_bvh(path) is first and read_bvh(str(path)) is first
        assert read_bvh(path, length_unit_m=0.01) is not first  # other options: another Motion
        bvh.keep_parsed(2)  # again: what it holds stays
        assert read_bvh(path) is first
        write_bvh(demo_motion(1.0, seed=2), path)  # new content at the same path
        second = read_bvh(path)
        assert second is not first and not np.array_equal(second.values, first.values)
        assert np.array_equal(second.values, parse_bvh_text(path.read_text(), path).values)
        with pytest.raises(BVHError):  # an unreadable file is still an error, and not kept
            path.write_text("HIERARCHY\n")
            read_bvh(path)
    finally:
        bvh.keep_parsed(0)
    write_bvh(demo_motion(1.0, seed=1), path)
    assert read_bvh(path) is not read_bvh(path)
