"""Readers for rotorwake run directories: read_run(DIR) -> Run."""
from .run import Run, read_run, read_vtp, read_vtp_polygons, read_vts

__all__ = ["Run", "read_run", "read_vtp", "read_vtp_polygons", "read_vts"]
