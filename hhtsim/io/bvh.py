"""Read and write Biovision Hierarchy (BVH) motion files.

The reader keeps every frame and the file's channel layout (per-joint channel order, 3- or
6-channel joints, End Sites), so :func:`write_bvh` reproduces the file's structure and values.
It accepts CRLF and tab separators, scientific notation and mixed rotation orders, and raises
:class:`~hhtsim.errors.BVHError` naming the file and line of anything it cannot use.

Position channels on a joint are either *added* to its OFFSET (the common convention, e.g.
the iClone CMU files whose root OFFSET holds the hip height) or are the joint's *absolute* local
translation that replaces OFFSET (the Bandai Namco files, where they equal OFFSET on every
non-root joint). ``position_channels="auto"`` decides per joint: replace when the channel values
lie nearer the OFFSET than the origin (median over frames); when every inner joint with
position channels replaces, the file's convention is "replace" and its roots replace too.
"""

from __future__ import annotations

import hashlib
import os
import re
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..errors import BVHError, ParameterError
from ..motion.motion import Motion
from ..motion.skeleton import POSITION_CHANNELS, ROTATION_CHANNELS, Skeleton
from ..motion.units import detect_length_unit, detect_up_axis
from .atomic import atomic_write_text

__all__ = ["keep_parsed", "read_bvh", "write_bvh", "parse_bvh_text"]

_VALID_CHANNELS = POSITION_CHANNELS + ROTATION_CHANNELS
_CANONICAL_CHANNEL = {c.lower(): c for c in _VALID_CHANNELS}
_FRAMES_RE = re.compile(r"^\s*Frames\s*:\s*(\S+)\s*$", re.IGNORECASE)
_FRAME_TIME_RE = re.compile(r"^\s*Frame\s+Time\s*:\s*(\S+)\s*$", re.IGNORECASE)


class _Tokens:
    """Header tokens with their 1-based line numbers."""

    def __init__(self, lines: list[str], path):
        self.items: list[tuple[str, int]] = []
        self.path = path
        self.motion_line = None
        for n, line in enumerate(lines, start=1):
            words = line.split()
            if words and words[0].upper() == "MOTION":
                self.motion_line = n
                break
            self.items.extend((w, n) for w in words)
        self.pos = 0
        self.last_line = len(lines)

    def peek(self) -> tuple[str | None, int]:
        if self.pos < len(self.items):
            return self.items[self.pos]
        return None, (self.motion_line or self.last_line)

    def take(self, expected: str | None = None) -> tuple[str, int]:
        tok, line = self.peek()
        if tok is None:
            what = f"{expected!r}" if expected else "more hierarchy"
            raise BVHError(f"hierarchy ends early; expected {what}", self.path, line)
        if expected is not None and tok.upper() != expected.upper():
            raise BVHError(f"expected {expected!r}, found {tok!r}", self.path, line)
        self.pos += 1
        return tok, line

    def take_name(self, kind: tuple[str, int]) -> tuple[str, int]:
        """The joint name after ROOT/JOINT: the rest of that line, so names with spaces
        ("Bip01 L Thigh", written by some exporters) survive; a "{" on the same line ends it."""
        words = []
        line = kind[1]
        while self.pos < len(self.items):
            tok, tline = self.items[self.pos]
            if tline != line or tok in ("{", "}"):
                break
            words.append(tok)
            self.pos += 1
        if not words:  # the name is missing, or on the next line
            return self.take()
        return " ".join(words), line

    def number(self, what: str) -> float:
        tok, line = self.take()
        try:
            v = float(tok)
        except ValueError:
            raise BVHError(f"expected a number for {what}, found {tok!r}", self.path, line) from None
        if not np.isfinite(v):
            raise BVHError(f"{what} must be finite, found {tok!r}", self.path, line)
        return v


def _decode(data: bytes, path) -> str:
    if not data.strip():
        raise BVHError("file is empty; expected a BVH file starting with 'HIERARCHY'", path, 1)
    if b"\x00" in data[:65536]:
        line = data[: data.index(b"\x00")].count(b"\n") + 1
        raise BVHError("file is binary (contains NUL bytes), not a text BVH file", path, line)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
        # Text BVH is ASCII in practice; many control bytes mean this is not text at all.
        ctrl = [k for k, ch in enumerate(text[:65536]) if ch < " " and ch not in "\r\n\t"]
        if ctrl:
            line = text[: ctrl[0]].count("\n") + 1
            raise BVHError(
                "file is not text (control bytes found), not a BVH file", path, line
            ) from None
        return text


def _parse_hierarchy(tok: _Tokens):
    names: list[str] = []
    parents: list[int] = []
    offsets: list[tuple[float, float, float]] = []
    channels: list[tuple[str, ...]] = []
    es_parents: list[int] = []
    es_offsets: list[tuple[float, float, float]] = []
    path = tok.path

    def offset(owner: str) -> tuple[float, float, float]:
        tok.take("OFFSET")
        return tuple(tok.number(f"OFFSET of {owner}") for _ in range(3))

    def joint(parent: int, name_line: tuple[str, int], kind: tuple[str, int]) -> None:
        name, line = name_line
        if name in ("{", "}"):
            raise BVHError(f"{kind[0]} has no name; expected '{kind[0]} <name>'", path, kind[1])
        if name in names:
            raise BVHError(f"joint name {name!r} is used twice", path, line)
        tok.take("{")
        idx = len(names)
        names.append(name)
        parents.append(parent)
        offsets.append(offset(name))
        chs: tuple[str, ...] = ()
        word, wline = tok.peek()
        if word is not None and word.upper() == "CHANNELS":
            tok.take()
            n_ch = tok.number(f"CHANNELS count of {name}")
            if n_ch != int(n_ch) or not 0 <= n_ch <= 6:
                raise BVHError(f"CHANNELS count of {name} must be 0..6, found {n_ch:g}", path, wline)
            got = []
            for _ in range(int(n_ch)):
                c, cline = tok.take()
                c = _CANONICAL_CHANNEL.get(c.lower(), c)  # "XROTATION", "xrotation" occur too
                if c not in _VALID_CHANNELS:
                    raise BVHError(
                        f"unknown channel {c!r} on joint {name}; expected one of "
                        f"{', '.join(_VALID_CHANNELS)}",
                        path,
                        cline,
                    )
                if c in got:
                    raise BVHError(f"channel {c} appears twice on joint {name}", path, cline)
                got.append(c)
            nrot = sum(c in ROTATION_CHANNELS for c in got)
            if nrot not in (0, 3):
                raise BVHError(
                    f"joint {name} has {nrot} rotation channels; expected 0 or all 3", path, wline
                )
            chs = tuple(got)
        channels.append(chs)
        while True:
            word, wline = tok.peek()
            if word is None:
                raise BVHError(f"hierarchy ends inside joint {name}; expected '}}'", path, wline)
            up = word.upper()
            if word == "}":
                tok.take()
                return
            if up == "JOINT":
                kind = tok.take()
                joint(idx, tok.take_name(kind), kind)
            elif up == "END":
                tok.take()
                tok.take("Site")
                tok.take("{")
                es_parents.append(idx)
                es_offsets.append(offset(f"End Site of {name}"))
                tok.take("}")
            else:
                raise BVHError(
                    f"unexpected {word!r} in joint {name}; expected JOINT, End Site or '}}'",
                    path,
                    wline,
                )

    tok.take("HIERARCHY")
    while True:
        word, line = tok.peek()
        if word is None:
            break
        if word.upper() != "ROOT":
            raise BVHError(f"expected 'ROOT' or 'MOTION', found {word!r}", path, line)
        kind = tok.take()
        joint(-1, tok.take_name(kind), kind)
    if not names:
        raise BVHError("hierarchy has no ROOT joint", path, line)
    if tok.motion_line is None:
        raise BVHError("no MOTION section after the hierarchy", path, tok.last_line)
    return names, parents, offsets, channels, es_parents, es_offsets


#: Anything but printable ASCII and blanks: frame data holds numbers only.
_NON_TEXT = re.compile(r"[^\x20-\x7e\t\r\n\f\v]")


def _parse_motion(lines: list[str], start: int, n_channels: int, path):
    """Parse the lines after MOTION (``start`` = 0-based index of the MOTION line)."""
    i = start + 1

    def header(regex, what: str, fix: str):
        nonlocal i
        while i < len(lines) and not lines[i].strip():
            i += 1
        if i >= len(lines):
            raise BVHError(f"file ends before '{what}'", path, len(lines))
        m = regex.match(lines[i])
        if not m:
            raise BVHError(f"expected '{what} {fix}', found {lines[i].strip()[:60]!r}", path, i + 1)
        i += 1
        return m.group(1), i

    raw_frames, line_f = header(_FRAMES_RE, "Frames:", "<count>")
    try:
        n_frames = int(raw_frames)
    except ValueError:
        raise BVHError(f"Frames: must be a whole number, found {raw_frames!r}", path, line_f) from None
    if n_frames < 0:
        raise BVHError(f"Frames: must be >= 0, found {n_frames}", path, line_f)
    raw_dt, line_dt = header(_FRAME_TIME_RE, "Frame Time:", "<seconds>")
    try:
        frame_time = float(raw_dt)
    except ValueError:
        raise BVHError(f"Frame Time: must be a number, found {raw_dt!r}", path, line_dt) from None
    if not (np.isfinite(frame_time) and frame_time > 0):
        raise BVHError(f"Frame Time: must be > 0 seconds, found {raw_dt!r}", path, line_dt)

    body = lines[i:]
    while body and not body[-1].strip():
        body.pop()
    first_line = i + 1
    if len(body) != n_frames:
        # a binary tail (a cut download, bytes appended by a tool) splits into odd "lines",
        # some blank: name it for what it is before counting lines
        junk = next((k for k, b in enumerate(body) if _NON_TEXT.search(b)), None)
        if junk is not None:
            after = f"after frame {junk - 1}" if junk else "before the first frame"
            fix = (f"; the {n_frames} frames the header declares end before it: cut the file after "
                   f"line {first_line + n_frames - 1}" if junk >= n_frames else
                   "; the file is damaged there")
            raise BVHError(f"binary data (NUL or non-text bytes) {after} at line {first_line + junk}{fix}",
                           path, first_line + junk)
        blank = [k for k, b in enumerate(body) if not b.strip()]
        if blank:
            raise BVHError("blank line inside the frame data", path, first_line + blank[0])
        if len(body) < n_frames:
            raise BVHError(
                f"motion is truncated: 'Frames: {n_frames}' but only {len(body)} frame lines follow",
                path,
                first_line + len(body),
            )
        raise BVHError(
            f"'Frames: {n_frames}' but {len(body)} frame lines follow; fix the Frames: count",
            path,
            first_line + n_frames,
        )
    if n_frames == 0:
        return np.zeros((0, n_channels)), frame_time
    counts = np.fromiter((len(ln.split()) for ln in body), dtype=np.int64, count=len(body))
    bad = np.flatnonzero(counts != n_channels)
    if bad.size:
        k = int(bad[0])
        raise BVHError(
            f"frame {k} has {counts[k]} values; the hierarchy declares {n_channels} channels",
            path,
            first_line + k,
        )
    # numpy's C parser in one pass (no list of millions of strings); if it stops early or
    # splits a token differently from str.split, find the offending line the slow way.
    try:
        values = np.fromstring("\n".join(body), dtype=np.float64, sep=" ")
        if values.size != n_frames * n_channels:
            raise ValueError("token count differs")
    except ValueError:
        for k, ln in enumerate(body):
            for v in ln.split():
                try:
                    float(v)
                except ValueError:
                    raise BVHError(
                        f"frame {k} holds {v!r}, which is not a number", path, first_line + k
                    ) from None
        values = np.array([float(v) for ln in body for v in ln.split()])
    values = values.reshape(n_frames, n_channels)
    finite = np.isfinite(values)
    if not finite.all():
        k, c = np.argwhere(~finite)[0]
        raise BVHError(
            f"frame {k} channel {c} is {body[k].split()[c]!r}; values must be finite",
            path,
            first_line + int(k),
        )
    return values, frame_time


def _position_modes(channels, offsets, parents, values, offsets_cols, mode: str) -> np.ndarray:
    J = len(channels)
    out = np.zeros(J, dtype=bool)
    cols_of = {}
    for j, chs in enumerate(channels):
        cols = [offsets_cols[j] + chs.index(c) for c in POSITION_CHANNELS if c in chs]
        if len(cols) == 3:
            cols_of[j] = cols
    for j, cols in cols_of.items():
        if mode == "replace":
            out[j] = True
        elif mode == "auto" and values.shape[0]:
            p = values[:, cols]
            o = np.asarray(offsets[j])
            out[j] = np.median(np.linalg.norm(p - o, axis=1)) < np.median(np.linalg.norm(p, axis=1))
    if mode == "auto":
        # A file whose inner joints carry position channels that replace their OFFSET (Bandai
        # Namco) writes its root's the same way: the root's OFFSET is then one frame's position,
        # which a travelling clip soon leaves, so the per-joint test would add it twice.
        # (inner: a grandparent above it, so neither a root nor a root under a placeholder)
        inner = [j for j in cols_of if parents[j] >= 0 and parents[parents[j]] >= 0
                 and np.linalg.norm(offsets[j]) > 0]
        if inner and all(out[j] for j in inner):
            for j in cols_of:
                out[j] = True
    return out


def parse_bvh_text(
    text: str,
    path=None,
    *,
    position_channels: str = "auto",
    length_unit_m: float | None = None,
    up_axis: str | None = None,
) -> Motion:
    """Parse BVH text into a :class:`Motion` (see :func:`read_bvh` for the parameters)."""
    if position_channels not in ("auto", "add", "replace"):
        raise ParameterError(
            f"position_channels={position_channels!r} must be 'auto', 'add' or 'replace'"
        )
    lines = text.splitlines()
    tok = _Tokens(lines, path)
    names, parents, offsets, channels, es_parents, es_offsets = _parse_hierarchy(tok)
    if tok.pos != len(tok.items):
        word, line = tok.peek()
        raise BVHError(f"unexpected {word!r} after the hierarchy; expected 'MOTION'", path, line)
    n_channels = sum(len(c) for c in channels)
    values, frame_time = _parse_motion(lines, tok.motion_line - 1, n_channels, path)
    col0 = np.concatenate([[0], np.cumsum([len(c) for c in channels])])
    skeleton = Skeleton(
        joint_names=tuple(names),
        parents=np.array(parents),
        offsets=np.array(offsets, dtype=np.float64).reshape(-1, 3),
        channels=tuple(channels),
        end_site_parents=np.array(es_parents, dtype=np.int64),
        end_site_offsets=np.array(es_offsets, dtype=np.float64).reshape(-1, 3),
        position_replaces_offset=_position_modes(channels, offsets, parents, values, col0,
                                                  position_channels),
    )
    fps = 1.0 / frame_time
    # axis and unit come from ~120 evenly spaced frames; only the result copies all values
    n = values.shape[0]
    sample = values[np.unique(np.linspace(0, n - 1, min(n, 120)).round().astype(int))] if n else values
    if up_axis is None:
        up_axis = detect_up_axis(Motion(skeleton, sample, fps))
    skeleton = replace(skeleton, up_axis=up_axis)
    if length_unit_m is None:
        length_unit_m = detect_length_unit(Motion(skeleton, sample, fps)).length_unit_m
    skeleton = skeleton.with_units(length_unit_m)
    meta = {"source": None if path is None else str(path), "frame_time_s": frame_time}
    return Motion(skeleton, values, fps, meta)


#: Motions of the files read_bvh parsed, newest last, while :func:`keep_parsed` is on (None: off).
_PARSED: dict | None = None
_PARSED_MAX = 0


def keep_parsed(n: int = 8) -> None:
    """Have :func:`read_bvh` keep, in this process, the Motions of the last ``n`` files it parsed
    and return the same Motion when a file is read again with the same path, content (sha256 of
    its bytes) and options. A batch worker reads a scenario's dances for every scenario (0.13 s
    for a 70 s Perfume dance; the bytes' hash, 5 ms). Motions are immutable, so one can be
    shared. ``n = 0`` turns it off; calling it again keeps what it holds (up to the new ``n``)."""
    global _PARSED, _PARSED_MAX
    _PARSED_MAX = max(0, int(n))
    if not _PARSED_MAX:
        _PARSED = None
        return
    _PARSED = {} if _PARSED is None else _PARSED
    while len(_PARSED) > _PARSED_MAX:
        _PARSED.pop(next(iter(_PARSED)))


def read_bvh(
    path: str | os.PathLike,
    *,
    position_channels: str = "auto",
    length_unit_m: float | None = None,
    up_axis: str | None = None,
) -> Motion:
    """Read a BVH file.

    Parameters
    ----------
    path : str or PathLike
    position_channels : {"auto", "add", "replace"}
        How position channels combine with OFFSET (module docstring); "auto" decides per joint.
    length_unit_m : float, optional
        Metres per file unit; detected from the skeleton's height when omitted
        (:func:`hhtsim.motion.units.detect_length_unit`).
    up_axis : {"Y", "Z"}, optional
        The file's vertical axis; detected from the poses when omitted (BVH is nearly always Y).

    Returns
    -------
    Motion
        Every frame of the file (a T-pose frame 0 is kept; see ``drop_rest_frame``), values
        as written (file units, degrees), ``fps = 1 / Frame Time``.

    Raises
    ------
    BVHError
        Naming the file and line, for anything that is not a well-formed BVH file.
    """
    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise BVHError("no such file", p) from None
    except IsADirectoryError:
        raise BVHError("is a directory, not a BVH file", p) from None
    except OSError as exc:
        raise BVHError(f"cannot read: {exc.strerror}", p) from None
    key = None
    if _PARSED is not None:
        key = (str(p), hashlib.sha256(data).hexdigest(), position_channels, length_unit_m, up_axis)
        kept = _PARSED.pop(key, None)
        if kept is not None:
            _PARSED[key] = kept  # the newest again
            return kept
    motion = parse_bvh_text(
        _decode(data, p), p, position_channels=position_channels,
        length_unit_m=length_unit_m, up_axis=up_axis,
    )
    if key is not None and _PARSED is not None:
        _PARSED[key] = motion
        while len(_PARSED) > _PARSED_MAX:
            _PARSED.pop(next(iter(_PARSED)))
    return motion


def _format_number(v: float) -> str:
    s = f"{v:.10g}"
    return "0" if s == "-0" else s


def bvh_text(motion: Motion, *, float_format: str = "%.10g") -> str:
    """The BVH text of a motion (hierarchy in the skeleton's layout, one line per frame)."""
    sk = motion.skeleton
    out: list[str] = ["HIERARCHY"]
    es_by_joint: dict[int, list[int]] = {}
    for e, p in enumerate(sk.end_site_parents):
        es_by_joint.setdefault(int(p), []).append(e)

    def vec(v) -> str:
        return " ".join(_format_number(float(x)) for x in v)

    def emit(j: int, depth: int) -> None:
        ind = "\t" * depth
        kind = "ROOT" if sk.parents[j] < 0 else "JOINT"
        out.append(f"{ind}{kind} {sk.joint_names[j]}")
        out.append(f"{ind}{{")
        out.append(f"{ind}\tOFFSET {vec(sk.offsets[j])}")
        if sk.channels[j]:
            out.append(f"{ind}\tCHANNELS {len(sk.channels[j])} {' '.join(sk.channels[j])}")
        for c in sk.children[j]:
            emit(c, depth + 1)
        for e in es_by_joint.get(j, []):
            out.append(f"{ind}\tEnd Site")
            out.append(f"{ind}\t{{")
            out.append(f"{ind}\t\tOFFSET {vec(sk.end_site_offsets[e])}")
            out.append(f"{ind}\t}}")
        out.append(f"{ind}}}")

    for r in sk.roots:
        emit(r, 0)
    out.append("MOTION")
    out.append(f"Frames: {motion.n_frames}")
    out.append(f"Frame Time: {_format_number(1.0 / motion.fps)}")
    values = np.where(motion.values == 0.0, 0.0, motion.values)  # no "-0"
    row_fmt = " ".join([float_format] * sk.n_channels)
    out.extend(row_fmt % tuple(row) for row in values)
    return "\n".join(out) + "\n"


def write_bvh(motion: Motion, path: str | os.PathLike, *, overwrite: bool = True) -> Path:
    """Write a motion as BVH, atomically (temporary file, then rename).

    Parameters
    ----------
    motion : Motion
    path : str or PathLike
        Destination. It may never be the file the motion was read from.
    overwrite : bool
        Replace an existing file at ``path``; with False an existing file is an error.

    Returns
    -------
    Path
        The written file.
    """
    if not isinstance(motion, Motion):
        raise ParameterError(f"write_bvh needs a Motion, got {type(motion).__name__}")
    p = Path(path)
    src = motion.meta.get("source")
    if src and p.exists() and Path(str(src)).exists() and os.path.samefile(src, p):
        raise ParameterError(f"refusing to overwrite the input file {p}; choose another path")
    if p.exists() and not overwrite:
        raise ParameterError(f"{p} exists; pass overwrite=True or choose another path")
    atomic_write_text(p, bvh_text(motion))
    return p
