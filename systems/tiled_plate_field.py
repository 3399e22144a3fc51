"""k and b under a flat square face pressed into a plate of compliant tiles:
side-by-side hydroelastic boxes of one thickness T, their tops flush, a
stiffer rectangular patch set in a softer base of four tiles, over the plate's own coordinates s = [s_x, s_y] (m,
along its surface frame's x and y from the surface point).

Drake's compliant box has the pressure p = E d / H, d the distance to the
box's nearest face and H its smallest half-dimension (T / 2 for a tile at
least T wide). A rigid face pressed a depth x below the flush tops, its
footprint F (a square of side a centred at s, turned by the angle yaw),
feels

    F(x) = sum_i (E_i / H) integral over F of min(x, d_i(u)) [u in tile i]

with d_i the horizontal distance to tile i's sides: each tile's own law
E_i A_i x / H over the part A_i of the face well inside it, and less within
x of a side, where the box's pressure falls to zero at the seam (a groove
x wide on both sides of it, deepest where the face spans the seam). k(s) is
the secant F_d / x_F at the press F(x_F) = F_d, b(s) the local damping:
Drake's SAP tau F'(x_F) (the tangent), or with Hunt-Crossley dissipation d
(lagged, similar) d F_d. Away from every seam by more than the footprint's
half-diagonal plus x_F, k is the tile's own E_i A / H and the blend of the
tiles under the face is area-weighted. The integral is a midpoint sum over
QUADRATURE x QUADRATURE points of the face (its kinks along the seams cost
it less than 0.2 %, tested against SceneGraph's contact surfaces)."""

import dataclasses as dc
import math

import numpy as np

# Midpoints per side of the face in the pressure integral.
QUADRATURE = 32
# Fixed-point steps x <- F_d / k(x) for the press depth (k(x) = F(x) / x
# varies by a few per cent over the depth: each step gains two digits).
DEPTH_STEPS = 6


@dc.dataclass(frozen=True)
class TiledPlateField:
    """The plate of the module's equations. stiffness k_0 (N/m): the base's
    secant k against the face far from the patch (E_0 = k_0 H / A); the
    patch's tiles have patch_ratio times its modulus. tau (s): the SAP
    relaxation time of b = tau F'; hunt_crossley_dissipation d (s/m) instead
    with `hunt_crossley` (b = d F_d). plate_size: the plate's sides (its
    outer tiles reach its edges); plate_centre: its centre, plate
    coordinates."""
    stiffness: float
    layer_thickness: float
    face_side: float
    press_force: float
    patch_centre: tuple = (0.0, 0.0)
    patch_size: tuple = (0.04, 0.03)
    patch_ratio: float = 3.0
    plate_centre: tuple = (0.0, 0.0)
    plate_size: tuple = (0.5, 0.5)
    tau: float = 0.0
    hunt_crossley_dissipation: float = 0.0
    hunt_crossley: bool = False
    face_yaw: float = 0.0

    def __post_init__(self):
        if not (self.stiffness > 0 and self.layer_thickness > 0 and self.face_side > 0
                and self.press_force > 0 and self.patch_ratio > 0):
            raise ValueError("need stiffness, layer_thickness, face_side, press_force and "
                             "patch_ratio > 0")

    # -- the tiles -------------------------------------------------------

    @property
    def H(self) -> float:
        return 0.5 * self.layer_thickness

    @property
    def face_area(self) -> float:
        return self.face_side ** 2

    @property
    def base_modulus(self) -> float:
        """E_0 = k_0 H / A (Pa)."""
        return self.stiffness * self.H / self.face_area

    @property
    def contact_radius(self) -> float:
        """The face's half-width (m): k under it is the tile's own from this
        far inside a tile (up to the groove)."""
        return 0.5 * self.face_side

    @property
    def has_patch(self) -> bool:
        return self.patch_ratio != 1.0 and min(self.patch_size) > 0

    # The StiffnessField's fields a map's measures and figure read.
    has_bump, bump_centre, bump_width, bump_ratio = False, (0.0, 0.0), 0.0, 1.0

    @property
    def patch_damping_ratio(self) -> float:
        return 1.0 if self.hunt_crossley else self.patch_ratio

    @property
    def damping(self) -> float:
        """The base's b far from the patch."""
        return self.hunt_crossley_dissipation * self.press_force if self.hunt_crossley \
            else self.tau * self.stiffness

    def edges(self) -> tuple[np.ndarray, np.ndarray]:
        """The cuts along x and along y (4 each: the plate's edges and the
        patch's), plate coordinates."""
        out = []
        for i in (0, 1):
            c, h = self.plate_centre[i], 0.5 * self.plate_size[i]
            p, w = self.patch_centre[i], 0.5 * self.patch_size[i]
            out.append(np.array([c - h, p - w, p + w, c + h]))
        return out[0], out[1]

    def tiles(self) -> list[tuple[float, float, float, float, float]]:
        """The five tiles (x0, x1, y0, y1, modulus ratio): the base's two
        strips the plate's full depth beside the patch (along x), the two
        between them (along y) and the patch (ratio patch_ratio; the base's
        1), so that the only seams off the patch's outline run along y from
        its corners."""
        xs, ys = self.edges()
        return [(xs[0], xs[1], ys[0], ys[3], 1.0), (xs[2], xs[3], ys[0], ys[3], 1.0),
                (xs[1], xs[2], ys[0], ys[1], 1.0), (xs[1], xs[2], ys[2], ys[3], 1.0),
                (xs[1], xs[2], ys[1], ys[2], self.patch_ratio)]

    # -- the law ---------------------------------------------------------

    def _points(self, s):
        """The face's quadrature points (N x Q^2 each of u_x, u_y) at the
        centres s (N x 2)."""
        q = (np.arange(QUADRATURE) + 0.5) / QUADRATURE - 0.5
        a, b = np.meshgrid(q * self.face_side, q * self.face_side)
        c, si = math.cos(self.face_yaw), math.sin(self.face_yaw)
        du, dv = (c * a - si * b).ravel(), (si * a + c * b).ravel()
        return s[:, :1] + du[None, :], s[:, 1:2] + dv[None, :]

    def _law(self, ux, uy, x):
        """(F(x), F'(x)) at the depths x (N) over the points (N x Q^2)."""
        w = self.base_modulus / self.H * self.face_area / QUADRATURE ** 2
        force, tangent = np.zeros(len(x)), np.zeros(len(x))
        for x0, x1, y0, y1, ratio in self.tiles():
            d = np.minimum(np.minimum(ux - x0, x1 - ux), np.minimum(uy - y0, y1 - uy))
            inside = d > 0
            if not inside.any():
                continue
            force += w * ratio * np.sum(np.where(inside, np.minimum(d, x[:, None]), 0.0),
                                        axis=1)
            tangent += w * ratio * np.sum(inside & (d > x[:, None]), axis=1)
        return force, tangent

    def press(self, s) -> dict:
        """At the face centres s (N x 2, or 2): the press depth x_F, the
        secant k = F_d / x_F, the tangent F'(x_F) and b, arrays."""
        s = np.atleast_2d(np.asarray(s, float))
        # A face clear of its tile's sides by more than the deepest press
        # (the base's) presses that tile alone: k = the tile's, F' = k.
        k, tangent = np.zeros(len(s)), np.zeros(len(s))
        reach = self.face_side / math.sqrt(2.0) + self.press_force / self.stiffness
        clear = np.zeros(len(s), bool)
        for x0, x1, y0, y1, ratio in self.tiles():
            inside = ((s[:, 0] - reach > x0) & (s[:, 0] + reach < x1)
                      & (s[:, 1] - reach > y0) & (s[:, 1] + reach < y1))
            k[inside], tangent[inside] = self.stiffness * ratio, self.stiffness * ratio
            clear |= inside
        x = np.where(clear, self.press_force / np.maximum(k, 1e-300), 0.0)
        near = ~clear
        if near.any():
            ux, uy = self._points(s[near])
            xn = np.full(len(ux), self.press_force / self.stiffness)
            for _ in range(DEPTH_STEPS):
                force, _ = self._law(ux, uy, xn)
                xn = np.where(force > 0, xn * self.press_force / np.maximum(force, 1e-300),
                              np.inf)
            x[near] = xn
            tangent[near] = self._law(ux, uy, xn)[1]
            k[near] = self.press_force / xn
        b = (np.full(len(s), self.hunt_crossley_dissipation * self.press_force)
             if self.hunt_crossley else self.tau * tangent)
        unknown = ~np.all(np.isfinite(s), axis=1)  # no position, no truth
        return {key: np.where(unknown, np.nan, v)
                for key, v in (("depth", x), ("k", k), ("tangent", tangent), ("b", b))}

    def at(self, s):
        """(k(s), b(s)) at the face centres s (2 x ..., as StiffnessField.at
        takes them): arrays of s's trailing shape."""
        s = np.asarray(s, float)
        shape = s.shape[1:]
        flat = s.reshape(2, -1).T
        k, b = np.empty(len(flat)), np.empty(len(flat))
        for i in range(0, len(flat), 2000):
            out = self.press(flat[i:i + 2000])
            k[i:i + 2000], b[i:i + 2000] = out["k"], out["b"]
        return k.reshape(shape), b.reshape(shape)

    def area_blend(self, s) -> np.ndarray:
        """The tiles' own k blended by the face's area over each (N), the
        law wherever the face is clear of every seam by more than x_F."""
        s = np.atleast_2d(np.asarray(s, float))
        ux, uy = self._points(s)
        k = np.zeros(len(s))
        for x0, x1, y0, y1, ratio in self.tiles():
            inside = (ux > x0) & (ux < x1) & (uy > y0) & (uy < y1)
            k += self.stiffness * ratio * inside.mean(axis=1)
        return k

    # -- the patch's outline ---------------------------------------------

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

    def truth_fields(self) -> dict:
        """The fields a summary's truth states (TiledPlateField(**them)
        rebuilds the field), with kind "tiled_plate"."""
        out = {f.name: getattr(self, f.name) for f in dc.fields(self)}
        out = {key: list(v) if isinstance(v, tuple) else v for key, v in out.items()}
        return {"kind": "tiled_plate", **out}
