"""hhtsim.edit (see DESIGN.md)."""
