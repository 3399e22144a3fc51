"""The force law between the probe's flat pressing face and an environment's
compliant hydroelastic body, from the geometry and Drake's pressure fields:
the force F(x) and its tangent stiffness F'(x) at a depth x of the face
below the body's "surface" frame, pressed along the frame's z.

Drake's compliant primitives (Drake's hydroelastic model) have the pressure
p = E e, with e the distance to the boundary over its largest value:
  box     e = d / H, d the distance to the nearest face, H the smallest
          half-dimension: under a face a depth x below the top, p = E x / H,
          F = (E A / H) x, linear (to the depth H, or less near a side);
  sphere  e = (R - r) / R, r the distance from the centre: a plane a depth x
          below the top cuts a disc of radius a = sqrt(2 R x - x^2), and a
          face covering it feels F = pi E x^2 (1 - 2 x / (3 R)), quadratic at
          first touch (a smaller face: the integral over the face, below).
The face is a square, as the tool's tip_face.obj is.

A ball-ended probe (models/tool_ball.sdf, radius r) pressed a depth x into a
body whose pressure near the surface is p = E d / H (d the depth below the
surface: a box's, or a cylinder's away from its caps, H = R there) feels
(BallPressLaw), by the divergence theorem over the immersed region V (p = 0
on the body's surface), F = -integral over V of grad p: on a flat surface
F = (E / H) pi x^2 (r - x / 3), the cap's volume times E / H; on a cylinder
of radius R, with the ball's centre a distance R + r - x from the axis,
F = (E / H) integral over the ball's disc of (R - rho_low)+, rho_low the
distance from the axis of the ball's lower surface there, along the radius
through the ball's centre (the cylinder's normal under it).

A body without a hydroelastic representation meets the ball in Drake's point
contact (the contact model's fallback, PointContactLaw): F = k x at the
penetration x, k the two geometries' point_contact_stiffness in series,
along the body's normal at the deepest point."""

import dataclasses as dc

import numpy as np
from pydrake.geometry import Box, Cylinder, Mesh, ReadObjToTriangleSurfaceMesh, Sphere
from scipy.optimize import brentq

# Angles in the sphere's integrals over the face (midpoint sums; the
# integrand's kinks, where the disc's rim crosses the face's edge, cost them
# less than 1e-5, tested).
THETA_SAMPLES = 3600


@dc.dataclass
class PressLaw:
    """The law F(x) of the face pressed a depth x into the body: `shape`
    "box" or "sphere", the modulus E (Pa), `size` (H, the box's smallest
    half-dimension, or R, the sphere's radius), the face's area A and side,
    and `depth`, how deep the law holds (past it the face goes through)."""
    shape: str
    E: float
    size: float
    A: float
    side: float
    depth: float

    def _sphere_integrals(self, x):
        """(F, F') of the sphere's law: in polar coordinates about the face's
        centre, out to the nearer of the face's edge rho_max(theta) and the
        disc's rim a, with u = sqrt(rho^2 + c^2), c = R - x, the radial
        integrals are closed: int p rho drho = (E / R) [R u^2 / 2 - u^3 / 3]
        and int dp/dx rho drho = (E / R) c [u] from u = c; summed over theta."""
        R, c = self.size, self.size - x
        theta = (np.arange(THETA_SAMPLES) + 0.5) * (2 * np.pi / THETA_SAMPLES)
        rho_max = 0.5 * self.side / np.maximum(np.abs(np.cos(theta)), np.abs(np.sin(theta)))
        u = np.hypot(np.minimum(rho_max, np.sqrt(max(R * R - c * c, 0.0))), c)
        dtheta = 2 * np.pi / THETA_SAMPLES
        force = self.E / R * np.sum(R * (u**2 - c**2) / 2 - (u**3 - c**3) / 3) * dtheta
        return float(force), float(self.E / R * c * np.sum(u - c) * dtheta)

    def force(self, x: float) -> float:
        """F(x) = integral over the face of p (N)."""
        if x <= 0:
            return 0.0
        if self.shape == "box":
            return self.E * self.A * x / self.size
        return self._sphere_integrals(x)[0]

    def stiffness(self, x: float) -> float:
        """The tangent stiffness F'(x) = integral over the face of dp/dx (N/m)."""
        if x <= 0:
            return 0.0
        if self.shape == "box":
            return self.E * self.A / self.size
        return self._sphere_integrals(x)[1]

    def capacity(self) -> float:
        """The most the body pushes back, F(depth) (N)."""
        return self.force(self.depth)

    def depth_at(self, force: float) -> float:
        """The depth x at which F(x) = force (at most the law's depth)."""
        if force <= 0:
            return 0.0
        if force >= self.capacity():
            return self.depth
        return brentq(lambda x: self.force(x) - force, 0.0, self.depth, xtol=1e-12)

    def modulus_for_secant(self, stiffness: float, force: float) -> float:
        """The modulus E that gives the secant stiffness F / x = `stiffness`
        at the press F = force: F scales with E, so E scales by force / F(x)
        at x = force / stiffness (the box's E = k H / A at any force)."""
        return self.E * force / self.force(force / stiffness)

    def truth_fields(self) -> dict:
        """The law's shape and sizes as the station's truth states them."""
        return {"shape": self.shape, "E": self.E, "A": self.A, "side": self.side,
                "depth": self.depth, ("H" if self.shape == "box" else "R"): self.size}


# Samples of the ball's law's integral over the ball's disc (midpoint sums
# in polar coordinates about the ball's axis, out to the flat surface's
# contact radius, which bounds a convex surface's): within 1e-4 of the
# flat surface's closed form, tested.
BALL_RADIAL_SAMPLES, BALL_ANGULAR_SAMPLES = 400, 360


@dc.dataclass
class BallPressLaw:
    """The law F(x) of a ball of radius `ball_radius` pressed a depth x into
    a body whose pressure rises as E d / H with the depth d under its
    surface, the surface flat (`surface_radius` inf: a box's top) or a
    cylinder's of radius surface_radius, pressed across its axis; `depth`,
    how deep the law holds (the ball's radius at most: past its equator the
    rod would enter). A, side: the ball's cross-section and diameter (the
    PressLaw's face's, for the truth's fields)."""
    shape: str
    E: float
    size: float
    ball_radius: float
    surface_radius: float
    depth: float

    @property
    def A(self) -> float:
        return float(np.pi * self.ball_radius ** 2)

    @property
    def side(self) -> float:
        return 2.0 * self.ball_radius

    def _integrals(self, x):
        """(F, F') on the cylinder: over the ball's disc, with c = R + r - x
        the centre's distance from the axis and z = c - sqrt(r^2 - rho^2) the
        lower surface's height, the immersed height R - sqrt(u^2 + z^2) (u
        across the axis), and its x-derivative z / sqrt(u^2 + z^2)."""
        r, R = self.ball_radius, self.surface_radius
        a = np.sqrt(max(min(r * r, 2 * r * x - x * x), 0.0))
        rho = (np.arange(BALL_RADIAL_SAMPLES) + 0.5) * (a / BALL_RADIAL_SAMPLES)
        theta = (np.arange(BALL_ANGULAR_SAMPLES) + 0.5) * (2 * np.pi / BALL_ANGULAR_SAMPLES)
        P, T = np.meshgrid(rho, theta)
        u = P * np.cos(T)
        z = (R + r - x) - np.sqrt(r * r - P * P)
        d = np.hypot(u, z)
        inside = d < R
        weight = P * (a / BALL_RADIAL_SAMPLES) * (2 * np.pi / BALL_ANGULAR_SAMPLES)
        scale = self.E / self.size
        return (float(scale * np.sum(np.where(inside, R - d, 0.0) * weight)),
                float(scale * np.sum(np.where(inside, z / d, 0.0) * weight)))

    def force(self, x: float) -> float:
        """F(x) (N)."""
        if x <= 0:
            return 0.0
        if np.isinf(self.surface_radius):
            return float(self.E / self.size * np.pi * x * x * (self.ball_radius - x / 3))
        return self._integrals(x)[0]

    def stiffness(self, x: float) -> float:
        """The tangent stiffness F'(x) (N/m)."""
        if x <= 0:
            return 0.0
        if np.isinf(self.surface_radius):
            return float(self.E / self.size * np.pi * (2 * self.ball_radius * x - x * x))
        return self._integrals(x)[1]

    capacity = PressLaw.capacity
    depth_at = PressLaw.depth_at
    modulus_for_secant = PressLaw.modulus_for_secant

    def truth_fields(self) -> dict:
        """The law's shape and sizes as the station's truth states them: H,
        the ball's radius r and the surface's R (none when flat)."""
        return {"shape": self.shape, "E": self.E, "A": self.A, "side": self.side,
                "depth": self.depth, "H": self.size, "r": self.ball_radius,
                "R": None if np.isinf(self.surface_radius) else self.surface_radius}


@dc.dataclass
class PointContactLaw:
    """Drake's point contact F(x) = k x at the penetration x, to the depth
    `depth` (the ball's radius: past its equator the rod would enter)."""
    k: float
    depth: float
    shape = "point"

    def force(self, x: float) -> float:
        """F(x) (N)."""
        return self.k * x if x > 0 else 0.0

    def stiffness(self, x: float) -> float:
        """F'(x) (N/m)."""
        return self.k if x > 0 else 0.0

    capacity = PressLaw.capacity
    depth_at = PressLaw.depth_at

    def truth_fields(self) -> dict:
        """The law as the station's truth states it."""
        return {"shape": self.shape, "k": self.k, "depth": self.depth}


def ball_press_law(body_shape, X_body_surface, E, ball_radius) -> BallPressLaw:
    """The BallPressLaw of a ball of radius ball_radius pressed at the point
    X_body_surface (the surface frame's position in the body's geometry
    frame) into a compliant Box (on a face, away from its sides) or Cylinder
    (on its curved side, across its axis, the geometry's z; the end caps at
    least two ball radii away)."""
    p = np.asarray(X_body_surface, float)
    r = float(ball_radius)
    if isinstance(body_shape, Box):
        H = min(body_shape.size()) / 2
        clear = min(body_shape.width() / 2 - abs(p[0]),
                    body_shape.depth() / 2 - abs(p[1])) - r
        return BallPressLaw("ball_on_box", E, H, r, np.inf, max(0.0, min(H, r, clear)))
    if isinstance(body_shape, Cylinder):
        R, half = body_shape.radius(), body_shape.length() / 2
        if not np.isclose(np.hypot(p[0], p[1]), R, atol=1e-9) or half - abs(p[2]) < 2 * r:
            raise ValueError("the cylinder's surface frame must be on its curved side, at "
                             "least two ball radii from its ends")
        # The pressure's scale is the largest distance to the boundary.
        return BallPressLaw("ball_on_cylinder", E, min(R, half), r, R, min(r, R))
    raise ValueError("the ball's force law needs a compliant Box or Cylinder")


def face_side(mesh_shape: Mesh) -> tuple[float, float]:
    """(area, side) of the probe's pressing face, a square mesh."""
    mesh = ReadObjToTriangleSurfaceMesh(mesh_shape.source().path(), mesh_shape.scale3())
    vertices = np.array([mesh.vertex(i) for i in range(mesh.num_vertices())])
    extent = vertices.max(axis=0) - vertices.min(axis=0)
    side = float(extent[0])
    if not np.isclose(mesh.total_area(), side * extent[1], rtol=1e-9) or \
            not np.isclose(extent[0], extent[1], rtol=1e-9):
        raise ValueError("the probe's pressing face must be a square mesh")
    return mesh.total_area(), side


def press_law(body_shape, X_body_surface, E, face) -> PressLaw:
    """The PressLaw of a face (Mesh) pressed at the point X_body_surface
    (the surface frame's position in the body's geometry frame) into a
    compliant Box or Sphere of modulus E."""
    A, side = face_side(face)
    if isinstance(body_shape, Box):
        H = min(body_shape.size()) / 2
        p = np.asarray(X_body_surface)
        # The pressure is E x / H down to H only as far from every side.
        clear = min(body_shape.width() / 2 - abs(p[0]),
                    body_shape.depth() / 2 - abs(p[1])) - side / np.sqrt(2)
        return PressLaw("box", E, H, A, side, max(0.0, min(H, clear)))
    if isinstance(body_shape, Sphere):
        R = body_shape.radius()
        if not np.allclose(X_body_surface, [0.0, 0.0, R], atol=1e-9):
            raise ValueError("the sphere's surface frame must be its top point")
        return PressLaw("sphere", E, R, A, side, R)
    raise ValueError("the force law needs a compliant Box or Sphere and a probe whose "
                     "collision geometry is its flat pressing face, a square mesh")
