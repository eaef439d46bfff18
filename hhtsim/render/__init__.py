"""hhtsim.render (see DESIGN.md)."""
