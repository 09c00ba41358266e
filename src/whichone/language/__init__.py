"""The language layer: reading scenes and requests from plain English."""
