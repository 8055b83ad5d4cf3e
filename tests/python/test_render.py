"""Rendering a kick to an RGB array with OSMesa."""
from __future__ import annotations

import numpy as np
import pytest

import kicklab


def test_render_kick_is_an_rgb_array():
    img = kicklab.render_kick(width=160, height=90, seed=1)
    assert img.shape == (90, 160, 3) and img.dtype == np.uint8
    assert img.std() > 10  # a picture, not a blank
    again = kicklab.render_kick(width=160, height=90, seed=1)
    np.testing.assert_array_equal(img, again)


def test_render_bad_input():
    with pytest.raises(ValueError, match="camera"):
        kicklab.render_kick(width=64, height=64, camera="drone")
    with pytest.raises(ValueError, match="width"):
        kicklab.render_kick(width=8, height=64)
