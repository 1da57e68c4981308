"""The job queue: how a committed design row reaches a solver and its result gets back."""
