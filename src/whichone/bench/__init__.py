"""The benchmark: every planner on the same scene files, with a simulated user (docs/scenes.md)."""
