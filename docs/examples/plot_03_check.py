"""
The physics gate: a clean dance, an arm through the chest, a repair
===================================================================

Every blend is replayed on a MuJoCo humanoid fitted to the dancer (height, mass, feet from the
clip) and measured: foot sliding while planted, ground penetration and floating, limbs through
the body, balance. A metric over its limit fails the verdict. Here the same built-in dance is
checked clean and with an artefact of known size: the right hand pushed 4 cm into the chest for
half a second (:mod:`hhtsim.physics.artefacts`). The repair moves only the offending arm.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

import hhtsim
from hhtsim.physics import artefacts
from hhtsim.render import plot_quality

dance = hhtsim.demo_motion(6.0, bpm=120, fps=30, seed=2)
body = hhtsim.build_model(dance.skeleton, reference=dance)
clean = hhtsim.check_motion(dance, body, progress=False)
hand = artefacts.hand_into_chest(dance, 0.04, 0.5, start_s=3.0, side="right", humanoid=body)
broken = hhtsim.check_motion(hand, body, progress=False)
for name, rep in (("clean", clean), ("hand in chest", broken)):
    print(f"{name:14s} {rep.verdict}  penalty {rep.penalty:.3f}  "
          f"self-penetration max {rep.summary['self_penetration_max_mm']:.0f} mm")
for f in broken.failures:
    print(f"  over limit: {f['metric']} = {f['value']:.3g} > {f['limit']:.3g}")

# %%
# What the gate saw, frame by frame (the quality plot ``hhtsim check --plot`` writes).
tmp = Path(tempfile.mkdtemp())
png = plot_quality(broken, tmp / "quality.png", title="right hand 4 cm into the chest")
plt.figure(figsize=(9, 8))
plt.imshow(plt.imread(png))
plt.axis("off")

# %%
# The repair, judged again on the same humanoid. With the clean dance as its source only the
# contact the clean dance does not have is treated, and only the right arm moves.
fixed, info = hhtsim.repair(hand, body, sources=[dance], progress=False)
after = info["report"]
print(f"repaired       {after.verdict}  penalty {after.penalty:.3f}  "
      f"self-penetration max {after.summary['self_penetration_max_mm']:.0f} mm")
plt.show()
