"""The pytest plugin that installing hsv-cosim registers (entry point ``pytest11``): the fixture
``hsv_run``, :func:`hsv_cosim.master.testing.run` writing its results into the test's
``tmp_path``. See :mod:`hsv_cosim.master.testing`."""
from __future__ import annotations

import functools

import pytest


@pytest.fixture
def hsv_run(tmp_path):
    """``hsv_run(scenario, stop=..., initial=..., outputs=..., fmu_dirs=...) -> Results``."""
    from .testing import run
    return functools.partial(run, results_dir=tmp_path)
