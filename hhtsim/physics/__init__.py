"""hhtsim.physics (see DESIGN.md)."""
