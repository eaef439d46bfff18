"""hhtsim.batch (see DESIGN.md)."""
