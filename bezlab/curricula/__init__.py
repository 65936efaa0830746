"""Curricula: stages with triggers and parameter schedules (see curriculum.py)."""

from bezlab.curricula.curriculum import Curriculum

__all__ = ["Curriculum"]
