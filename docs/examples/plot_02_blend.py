"""
Blend two dances: one dancer's arms on another's steps
=======================================================

The paper's Fig. 2 recipe as a scenario: the base dance keeps its root, legs and posture; the
upper body's IMFs (and the arms' posture) come from the other dance, warped onto the base's
beats first. The shipped ``scenarios/perfume_upper_on_salsa_steps.toml`` reads any two dances
saved under its file names; here two built-in dances stand in for Perfume and the salsa.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

import hhtsim
from hhtsim.physics.contacts_pass import blend_arm_pass
from hhtsim.render import render_stacked_sheet

data = Path(tempfile.mkdtemp())
(data / "cmu").mkdir()
(data / "perfume").mkdir()
base = hhtsim.demo_motion(12.0, bpm=150, fps=30, seed=4)   # stands in for the salsa
arms = hhtsim.demo_motion(16.0, bpm=120, fps=40, seed=5)   # ... and for Perfume
hhtsim.write_bvh(base, data / "cmu" / "60_01_scaled.bvh")
hhtsim.write_bvh(arms, data / "perfume" / "aachan.bvh")

scenarios = Path(hhtsim.__file__).parents[1] / "scenarios"  # in a source checkout
scenario = scenarios / "perfume_upper_on_salsa_steps.toml"
result = hhtsim.run_blend(scenario, data_root=data, progress=False,
                          arm_pass=blend_arm_pass)   # [output] separate_arms: the physics pass
op = result.fidelity["operations"][0]
print(f"{result.motion.n_frames} frames at {result.motion.fps:g} fps on the base's skeleton")
print("hands and forearms seen from the chest, correlation with the arms' dance "
      f"{op['end_effector_corr_source']:.2f}, with the base {op['end_effector_corr_base']:.2f}")
against = result.report["beat_alignment"]["against"]["base"]
blend = against["scores"]["blend"]
gain = against["bas_blend_minus_base"]
print(f"arm accents on the base's beats: BAS {blend['bas']:.3f} ({gain:+.3f} against the "
      f"base's own arms), phase-locked: {blend['locked']}")

# %%
# The arms' dance (top), the blend (middle) and the base (bottom) at the same instants,
# rendered offscreen on the humanoid the physics gate uses.
rows = [result.sources["perfume"], result.motion, result.sources["salsa"]]
png = render_stacked_sheet(rows, ["arms from", "blend", "base"], data / "stacked.png",
                           size=(150, 200), progress=False)
plt.figure(figsize=(9, 6))
plt.imshow(plt.imread(png))
plt.axis("off")
plt.show()
