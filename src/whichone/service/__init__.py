"""The HTTP service for robot stacks: sessions over JSON, stored in SQLite (`whichone serve`)."""
