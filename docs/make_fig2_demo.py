"""docs/fig2_stacked_demo.png: the Fig. 2 scenario on the built-in demo dances, stacked.

The shipped ``scenarios/perfume_upper_on_salsa_steps.toml`` run on two of hhtsim's own
demo dances saved under its file names (``cmu/60_01_scaled.bvh``, the base, and
``perfume/aachan.bvh``), then the dance the arms come from, the blend and the base shot at the
same six instants (``hhtsim.render.render_stacked_sheet``). The Perfume and CMU capture may not
be redistributed, so the README shows this; ``hhtsim blend
scenarios/perfume_upper_on_salsa_steps.toml --data ../shared/data -o fig2 --check --render``
writes ``fig2/contact_sheet_stacked.png`` of the real one.

Run: ``.venv/bin/python docs/make_fig2_demo.py [OUT.png]`` (about 30 s).
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def main(argv) -> int:
    import hhtsim
    from hhtsim.edit import run_blend
    from hhtsim.motion.demo import demo_motion
    from hhtsim.physics.contacts_pass import blend_arm_pass
    from hhtsim.render import render_stacked_sheet

    out = Path(argv[0]) if argv else ROOT / "docs" / "fig2_stacked_demo.png"
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp)
        (data / "cmu").mkdir()
        (data / "perfume").mkdir()
        hhtsim.write_bvh(demo_motion(12.0, bpm=150, fps=30, seed=4), data / "cmu" / "60_01_scaled.bvh")
        hhtsim.write_bvh(demo_motion(16.0, bpm=120, fps=40, seed=5), data / "perfume" / "aachan.bvh")
        result = run_blend(ROOT / "scenarios" / "perfume_upper_on_salsa_steps.toml", data_root=data,
                           progress=False, arm_pass=blend_arm_pass)
    rows = [result.sources["perfume"], result.motion, result.sources["salsa"]]
    render_stacked_sheet(rows, ["arms from", "blend", "base"], out, size=(150, 200), progress=False)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
