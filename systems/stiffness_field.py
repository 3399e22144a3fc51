"""A plane's Kelvin-Voigt k and b as functions of the position in it: a
softer base, a stiffer rectangular patch and a smooth bump, over the plane's
own coordinates s = [s_x, s_y] (m, along its frame's x and y axes from its
point):

    k(s) = k_0 (1 + (r_k - 1) 1_R(s)) (1 + (r_g - 1) g(s))
    b(s) = b_0 (1 + (r_b - 1) 1_R(s)) (1 + (r_g - 1) g(s))

with 1_R the indicator of the closed rectangle R of centre c and half sizes
h (|s_x - c_x| <= h_x and |s_y - c_y| <= h_y), and g(s) = exp(-|s - c_g|^2 /
(2 sigma^2)) the bump of centre c_g and width sigma. The same expressions
evaluate on numbers, numpy arrays and Drake's symbolic Expressions (the
plant's), so that the plant's law and its truth are one definition."""

import dataclasses as dc
import math

import numpy as np
from pydrake.symbolic import exp as sym_exp
from pydrake.symbolic import if_then_else, logical_and


@dc.dataclass(frozen=True)
class StiffnessField:
    """k(s), b(s) of the module's equations. patch_ratio r_k and
    patch_damping_ratio r_b scale the base inside the patch (1: no patch),
    bump_ratio r_g is the bump's peak factor (1: no bump)."""
    stiffness: float
    damping: float
    patch_centre: tuple = (0.0, 0.0)
    patch_size: tuple = (0.0, 0.0)
    patch_ratio: float = 1.0
    patch_damping_ratio: float = 1.0
    bump_centre: tuple = (0.0, 0.0)
    bump_width: float = 0.0
    bump_ratio: float = 1.0

    def __post_init__(self):
        if not (self.stiffness > 0 and self.damping >= 0 and self.patch_ratio > 0
                and self.patch_damping_ratio > 0 and self.bump_ratio > 0
                and min(self.patch_size) >= 0 and self.bump_width >= 0):
            raise ValueError("need stiffness, the ratios > 0 and damping, the patch's size "
                             "and the bump's width >= 0")

    @property
    def has_patch(self) -> bool:
        return (self.patch_ratio != 1.0 or self.patch_damping_ratio != 1.0) and \
            min(self.patch_size) > 0

    @property
    def has_bump(self) -> bool:
        return self.bump_ratio != 1.0 and self.bump_width > 0

    @property
    def is_uniform(self) -> bool:
        return not (self.has_patch or self.has_bump)

    def inside(self, s):
        """Whether s is in the patch's closed rectangle: a symbolic Formula
        for Expressions, a bool (array) for numbers."""
        (cx, cy), (w, h) = self.patch_centre, self.patch_size
        first, second = abs(s[0] - cx) <= 0.5 * w, abs(s[1] - cy) <= 0.5 * h
        if isinstance(first, (bool, np.bool_, np.ndarray)):
            return np.logical_and(first, second)
        return logical_and(first, second)

    def bump(self, s):
        """g(s), the bump's shape (0 without a bump)."""
        if not self.has_bump:
            return 0.0
        r2 = (s[0] - self.bump_centre[0]) ** 2 + (s[1] - self.bump_centre[1]) ** 2
        x = -r2 / (2.0 * self.bump_width ** 2)
        return np.exp(x) if isinstance(x, (float, np.ndarray)) else sym_exp(x)

    def at(self, s):
        """(k(s), b(s)) at the plane coordinates s (2, numbers, arrays of
        equal shape, or Expressions)."""
        bump = 1.0 + (self.bump_ratio - 1.0) * self.bump(s)
        if not self.has_patch:
            return self.stiffness * bump, self.damping * bump
        inside = self.inside(s)
        if isinstance(inside, (bool, np.bool_, np.ndarray)):
            rk = np.where(inside, self.patch_ratio, 1.0)
            rb = np.where(inside, self.patch_damping_ratio, 1.0)
        else:
            rk = if_then_else(inside, self.patch_ratio, 1.0)
            rb = if_then_else(inside, self.patch_damping_ratio, 1.0)
        return self.stiffness * rk * bump, self.damping * rb * bump

    def patch_corners(self) -> np.ndarray:
        """The patch's corners (4 x 2, plane coordinates, counter-clockwise)."""
        (cx, cy), (w, h) = self.patch_centre, self.patch_size
        return np.array([[cx - w / 2, cy - h / 2], [cx + w / 2, cy - h / 2],
                         [cx + w / 2, cy + h / 2], [cx - w / 2, cy + h / 2]])

    def boundary_distance(self, s) -> np.ndarray:
        """The distance (m) from each point of s (N x 2) to the patch's
        outline (inf without a patch)."""
        s = np.atleast_2d(np.asarray(s, float))
        if not self.has_patch:
            return np.full(len(s), math.inf)
        (cx, cy), (w, h) = self.patch_centre, self.patch_size
        dx, dy = np.abs(s[:, 0] - cx) - w / 2, np.abs(s[:, 1] - cy) - h / 2
        outside = np.hypot(np.maximum(dx, 0.0), np.maximum(dy, 0.0))
        return np.where((dx <= 0) & (dy <= 0), np.minimum(-dx, -dy), outside)
