"""
Can a simulated body perform it? Forward simulation in MuJoCo
=============================================================

Beside the kinematic gate, hhtsim can *perform* a motion: a simulation-ready humanoid of the
same rig (segment masses from de Leva's tables, ball joints limited to the clip's own range,
feet as sphere sets with friction) tracks it at a 2 ms step with inverse-dynamics
feed-forward, joint PD feedback and a residual force on the root (residual force control).
How far the simulated body strays (MPJPE) and how much non-physical help the root needs
(residual force, as a share of body weight) measure how physical the motion is. Lowering the
same dance 5 cm into the floor raises the help it needs.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

import hhtsim
from hhtsim.physics import artefacts
from hhtsim.physics.simmodel import build_sim_model
from hhtsim.physics.simreport import simulation_report
from hhtsim.physics.simulate import simulate
from hhtsim.render.sim_plot import plot_simulation

dance = hhtsim.demo_motion(4.0, bpm=120, fps=30, seed=3)
sim = build_sim_model(dance)
clean = simulation_report(dance, simulate(dance, sim, progress=False), source="clean")
lowered = artefacts.shift_floor(dance, -0.05)
sunk = simulation_report(lowered, simulate(lowered, sim, progress=False), source="lowered 5 cm")
for rep in (clean, sunk):
    track, force = rep["tracking_mm"]["global"], rep["residual_force"]["pct_body_weight"]
    print(f"{rep['source']:13s} performed {rep['performed']}, MPJPE median {track['median']:.1f} mm, "
          f"root residual force RMS {force['rms']:.0f} % of body weight")

# %%
# Frame by frame: tracking error, the root's residual force and torque, the ground reaction
# force of each foot (what ``hhtsim simulate`` writes as ``simulation.png``).
png = plot_simulation(clean, Path(tempfile.mkdtemp()) / "simulation.png")
plt.figure(figsize=(9, 7))
plt.imshow(plt.imread(png))
plt.axis("off")
plt.show()
