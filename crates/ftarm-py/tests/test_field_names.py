"""The core names fields (base, tip, allow_outside_limits); the Python package spells them as
its keyword arguments. The CLI gets the same bad inputs in crates/ftarm-cli/tests/field_names.rs
and must say --base, --tip and --allow-outside-limits instead."""

import os
import re

import numpy as np
import pytest

import ftarm

PANDA_URDF = os.path.join(os.path.dirname(__file__), "..", "..", "ftarm", "tests", "data", "urdf", "panda.urdf")


def test_a_bad_link_names_the_keyword():
    for keyword in ["base", "tip"]:
        with pytest.raises(ValueError) as e:
            ftarm.Robot.from_urdf(PANDA_URDF, **{keyword: "nonesuch"})
        message = str(e.value)
        assert f": {keyword} 'nonesuch': no such link; links: " in message, message
        assert "--" not in message, message


def test_an_angle_outside_the_limits_names_the_keyword_that_allows_it():
    panda = ftarm.Robot.preset("panda")
    q = np.radians([170, 0, 0, -90, 0, 90, 45])
    with pytest.raises(ValueError) as e:
        panda.selfmotion(q, max_steps=1)
    assert str(e.value) == (
        "q: joint 1 at 170° is outside its limits [-166.0031°, 166.0031°] "
        "(allow_outside_limits=True to analyse such a configuration)"
    )
    assert not re.search(r"--[a-z]", str(e.value))
