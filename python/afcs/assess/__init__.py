"""Criteria: turn metrics into verdicts."""

from .criteria import Criterion, Verdict, evaluate, unit_of, with_unit  # noqa: F401
