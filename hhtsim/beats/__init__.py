"""hhtsim.beats (see DESIGN.md)."""
