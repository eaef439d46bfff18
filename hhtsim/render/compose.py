"""Pictures put together: captions on frames, panels side by side, contact-sheet rows.

Text is drawn with Pillow after the GL read-back, so both backends get the same captions.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

__all__ = ["caption", "sheet", "side_by_side"]

_TEXT = (255, 255, 255)
_BAND = (20, 22, 30)


@lru_cache(maxsize=8)
def _font(px: int):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=px)
    except TypeError:  # pragma: no cover - Pillow < 10.1 has one bitmap size
        return ImageFont.load_default()


def _text_px(height: int) -> int:
    return int(np.clip(round(height / 30), 10, 28))


def caption(frame: np.ndarray, lines, *, alpha: float = 0.6) -> np.ndarray:
    """``frame`` with ``lines`` of text on a dark translucent band at the top.

    Parameters
    ----------
    frame : np.ndarray [shape=(height, width, 3), dtype=uint8]
        Not changed.
    lines : sequence of str
        Empty strings are skipped; lines wider than the frame are broken at ", ".

    Returns
    -------
    np.ndarray [shape=(height, width, 3), dtype=uint8]
        A new, C-contiguous array.
    """
    from PIL import Image, ImageDraw

    out = np.array(frame, dtype=np.uint8, order="C", copy=True)
    h, w = out.shape[:2]
    px = _text_px(h)
    font = _font(px)
    pad = max(2, px // 4)
    lines = [piece for text in lines if text for piece in _wrap(text, font, w - 2 * pad)]
    if not lines:
        return out
    band_h = min(h, pad + len(lines) * (px + pad))
    band = out[:band_h]
    keep = round((1.0 - alpha) * 256)  # integer blend: a float one cost ~1 ms a frame
    band[:] = ((band.astype(np.uint16) * keep + (np.array(_BAND) * (256 - keep)).astype(np.uint16)) >> 8)
    img = Image.fromarray(band)
    draw = ImageDraw.Draw(img)
    for i, text in enumerate(lines):
        draw.text((pad + 1, pad + i * (px + pad)), text, fill=_TEXT, font=font)
    out[:band_h] = np.asarray(img)
    return out


def _wrap(text: str, font, width_px: int) -> list[str]:
    """``text`` broken at ", " (findings) so each line fits ``width_px`` where it can."""
    parts = text.split(", ")
    lines, cur = [], ""
    for part in parts:
        cand = f"{cur}, {part}" if cur else part
        if cur and font.getlength(cand) > width_px:
            lines.append(cur)
            cur = part
        else:
            cur = cand
    return [*lines, cur]


def side_by_side(panels, labels=None) -> np.ndarray:
    """Panels of equal height joined left to right, each labelled at its bottom-left.

    Parameters
    ----------
    panels : sequence of np.ndarray [shape=(height, width_i, 3), dtype=uint8]
    labels : sequence of str, optional

    Returns
    -------
    np.ndarray [shape=(height, sum(width_i), 3), dtype=uint8]
    """
    panels = [np.asarray(p) for p in panels]
    if labels:
        panels = [_label(p, lab) for p, lab in zip(panels, labels)]
    return np.ascontiguousarray(np.concatenate(panels, axis=1))


def _label(panel: np.ndarray, text: str) -> np.ndarray:
    if not text:
        return panel
    from PIL import Image, ImageDraw

    h = panel.shape[0]
    px = _text_px(h)
    pad = max(2, px // 4)
    img = Image.fromarray(np.ascontiguousarray(panel))
    draw = ImageDraw.Draw(img)
    font = _font(px)
    x0, y0 = pad, h - px - 2 * pad
    tw = draw.textlength(text, font=font)
    draw.rectangle((0, y0 - pad, x0 + tw + pad, h), fill=_BAND)
    draw.text((x0, y0), text, fill=_TEXT, font=font)
    return np.asarray(img)


def sheet(shots, labels, *, columns: int | None = None, gap_px: int = 4) -> np.ndarray:
    """Shots in a grid (one row by default), each labelled, separated by white gaps.

    Parameters
    ----------
    shots : sequence of np.ndarray [shape=(height, width, 3), dtype=uint8]
        All the same size.
    labels : sequence of str
        One per shot ("t = 1.20 s").
    columns : int, optional
        Shots per row (default: all in one row, like the paper's Fig. 1a).

    Returns
    -------
    np.ndarray [shape=(rows * (height + gap) - gap, columns * (width + gap) - gap, 3)]
    """
    shots = [_label(np.asarray(s), lab) for s, lab in zip(shots, labels)]
    n = len(shots)
    cols = n if not columns else min(int(columns), n)
    rows = -(-n // cols)
    h, w = shots[0].shape[:2]
    out = np.full((rows * (h + gap_px) - gap_px, cols * (w + gap_px) - gap_px, 3), 255, np.uint8)
    for k, s in enumerate(shots):
        r, c = divmod(k, cols)
        out[r * (h + gap_px): r * (h + gap_px) + h, c * (w + gap_px): c * (w + gap_px) + w] = s
    return out
