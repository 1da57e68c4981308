"""Benchmarks: ``python -m tests.benchmarks.bench_<name>`` prints a table and writes JSON.

They are not collected by pytest (files are named ``bench_*.py``); ``python -m
tests.benchmarks`` runs them all.
"""
