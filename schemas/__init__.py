"""Typed requests and results shared by the service and the solvers (pydantic v2)."""
