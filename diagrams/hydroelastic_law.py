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
The face is a square, as the tool's tip_face.obj is."""

import dataclasses as dc

import numpy as np
from pydrake.geometry import Box, Mesh, ReadObjToTriangleSurfaceMesh, Sphere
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
