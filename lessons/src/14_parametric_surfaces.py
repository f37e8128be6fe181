# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.8
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown] slideshow={"slide_type": "slide"}
# # 14 · Parametric surfaces
#
# **Objectives.** After this lesson you can
#
# 1. read a surface as a map $Q(u, v)$ from a parameter rectangle into space, and name its
#    isoparametric curves;
# 2. derive the partial derivatives and the unit normal $\dfrac{Q_u \times Q_v}{|Q_u \times Q_v|}$
#    of an ellipsoid with SymPy, and say what goes wrong at its poles;
# 3. build a surface of revolution from any curve and a swept surface from a profile and a path,
#    and explain why a rotation-minimizing frame beats the Frenet frame for sweeping;
# 4. turn a 3D view and reshape a surface through its generating curve in a widget.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: curves were maps from an interval; surfaces are maps from a rectangle. Every
# tool carries over one parameter at a time: hold v fixed and you have a curve in u. The one
# genuinely new object is the normal, which needs both directions at once. Keep the ellipsoid
# on the board: it is the running example of the notes (002) and it already shows the pole
# problem we handle in code.

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import numpy as np
import sympy as sp
import splinelab as sl
from splinelab.surfaces import ellipsoid, revolution, sweep
from splinelab.lesson import check, check_close, check_equal

rng = np.random.default_rng(14)
u, v = sp.symbols("u v", real=True)

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: a curve that moves
#
# Fix $v$ and let $u$ run: $Q(\cdot, v)$ is a curve, an **isoparametric curve**. As $v$ changes,
# that curve moves and bends through space, and the trace it leaves is the surface. The two
# families of isoparametric curves ($u$ = const, $v$ = const) draw the familiar wireframe.
#
# At a point the two partial derivatives $Q_u = \partial Q/\partial u$ and $Q_v = \partial Q/\partial v$
# are the velocities of the two isoparametric curves through it. Both lie in the tangent plane,
# so their cross product is perpendicular to it: the **normal**
# $n = (Q_u \times Q_v)/|Q_u \times Q_v|$, which shading needs at every vertex.
# Its direction depends on the order of $u$ and $v$ (swap them and $n$ flips).

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The ellipsoid, derived
#
# The notes' example: $x = a\cos v\cos u$, $y = b\cos v\sin u$, $z = c\sin v$ with longitude
# $u \in [0, 2\pi]$ and latitude $v \in [-\pi/2, \pi/2]$.

# %% slideshow={"slide_type": "fragment"}
a, b, c = sp.symbols("a b c", positive=True)
Q = sp.Matrix(
    [
        a * sp.cos(v) * sp.cos(u),
        b * sp.cos(v) * sp.sin(u),
        c * sp.sin(v),
    ]
)
Qu, Qv = Q.diff(u), Q.diff(v)
N = Qu.cross(Qv)
N.applyfunc(sp.factor).T

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(Q[0]**2 / a**2 + Q[1]**2 / b**2 + Q[2]**2 / c**2, 1,
            "every point satisfies x²/a² + y²/b² + z²/c² = 1")
check_equal(N, sp.cos(v) * sp.Matrix([b * c * sp.cos(v) * sp.cos(u), a * c * sp.cos(v) * sp.sin(u),
                                      a * b * sp.sin(v)]),
            "Q_u × Q_v = cos v · (bc cos v cos u, ac cos v sin u, ab sin v)");

# %% [markdown] slideshow={"slide_type": "subslide"}
# $Q_u \times Q_v = \cos v\,\big(bc\cos v\cos u,\; ac\cos v\sin u,\; ab\sin v\big)$. Compare with the
# gradient of the implicit function $F = x^2/a^2 + y^2/b^2 + z^2/c^2$: it is the same direction,
# scaled by $abc\cos v/2$. Two independent routes to the normal agree:

# %% slideshow={"slide_type": "fragment"}
grad = sp.Matrix([2 * Q[0] / a**2, 2 * Q[1] / b**2, 2 * Q[2] / c**2])
sp.simplify(N - (a * b * c * sp.cos(v) / 2) * grad).T

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(N, (a * b * c * sp.cos(v) / 2) * grad, "Q_u × Q_v = (abc cos v / 2) · ∇F")
check_equal(Qu.subs(v, sp.pi / 2), sp.zeros(3, 1), "at the poles Q_u = 0, so the cross product is 0");

# %% [markdown] slideshow={"slide_type": "notes"}
# The pole is a property of the parametrization, not of the surface: the ellipsoid is perfectly
# smooth at its north pole, but every meridian passes through it, so "moving in u" does not move
# at all. The numeric code falls back on the next term of the expansion there.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The numeric mirror
#
# `splinelab.surfaces.ellipsoid` gives the same map with exact partials; `normal` is unit,
# perpendicular to both partials, and equals the normalized gradient, even at the poles.

# %% slideshow={"slide_type": "subslide"}
E = ellipsoid(rx=2.0, ry=1.0, rz=0.5)


def numeric(expr):
    """SymPy vector -> numpy function of (u, v), shape (m, 3)."""
    fn = sp.lambdify(
        (u, v),
        list(expr.subs({a: 2, b: 1, c: sp.Rational(1, 2)})),
        "numpy",
    )
    return lambda uu, vv: np.stack(
        np.broadcast_arrays(*fn(uu, vv)), axis=-1
    )


uu, vv = rng.uniform(0, 2 * np.pi, 25), rng.uniform(-1.5, 1.5, 25)
pts = E(uu, vv, grid=False)
n = E.normal(uu, vv, grid=False)
print(
    "normal at the north pole:", E.normal(0.7, np.pi / 2).round(12)
)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(pts, numeric(Q)(uu, vv), "ellipsoid points = the SymPy map", atol=1e-12)
check_close(E.derivative(1, 0)(uu, vv, grid=False), numeric(Qu)(uu, vv), "Q_u = SymPy's", atol=1e-12)
check_close(E.derivative(0, 1)(uu, vv, grid=False), numeric(Qv)(uu, vv), "Q_v = SymPy's", atol=1e-12)
check_close(np.linalg.norm(n, axis=1), np.ones(25), "the normal is a unit vector")
check(all(np.allclose(np.sum(n * d(uu, vv, grid=False), axis=1), 0.0, atol=1e-12)
          for d in (E.derivative(1, 0), E.derivative(0, 1))), "… perpendicular to Q_u and Q_v")
g = pts / np.array([4.0, 1.0, 0.25])                   # the gradient direction
check_close(n, g / np.linalg.norm(g, axis=1, keepdims=True), "… and equal to the unit gradient",
            atol=1e-12)
check(np.allclose(E.derivative(1, 0)(0.7, np.pi / 2), 0.0)
      and np.allclose(E.normal(0.7, np.pi / 2), [0, 0, 1])
      and np.allclose(E.normal(0.7, -np.pi / 2), [0, 0, -1]),
      "at the poles Q_u = 0, and the normal is still (0, 0, ±1)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Surfaces of revolution
#
# Rotate a curve $C(t) = (\rho(t), 0, z(t))$ about the $z$ axis:
# $Q(t, \theta) = (\rho(t)\cos\theta,\ \rho(t)\sin\theta,\ z(t))$. The $t$-curves are copies of
# the profile (meridians), the $\theta$-curves are circles (parallels). The normal:

# %% slideshow={"slide_type": "fragment"}
rho, z = sp.Function("rho")(u), sp.Function("z")(u)
R = sp.Matrix([rho * sp.cos(v), rho * sp.sin(v), z])
NR = sp.simplify(R.diff(u).cross(R.diff(v)))
NR.T

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(NR, rho * sp.Matrix([-z.diff(u) * sp.cos(v), -z.diff(u) * sp.sin(v), rho.diff(u)]),
            "Q_t × Q_θ = ρ (−z′ cos θ, −z′ sin θ, ρ′)");

# %% [markdown] slideshow={"slide_type": "fragment"}
# $Q_t \times Q_\theta = \rho\,(-z'\cos\theta,\ -z'\sin\theta,\ \rho')$: the profile's own normal
# $(-z', \rho')$ turned with the meridian, times $\rho$. It is zero exactly where one of the two
# factors is: where the profile touches the axis ($\rho = 0$, the pole again), **or** where the
# profile itself stops, $\rho' = z' = 0$ (a stationary point of the profile, for example a cubic
# whose first two control points coincide), even far from the axis. Numerically, any `Curve`
# works, here a cubic Bézier vase:

# %% slideshow={"slide_type": "subslide"}
profile = sl.Bezier(
    [
        [1.0, 0.0, 0.0],
        [1.8, 0.0, 0.6],
        [0.3, 0.0, 1.2],
        [0.9, 0.0, 2.0],
    ]
)
vase = revolution(profile)
t_, th = np.linspace(0, 1, 9), np.linspace(0, 2 * np.pi, 13)
grid = vase(t_, th)
print("grid of points:", grid.shape)

# %% slideshow={"slide_type": "skip"} tags=["check"]
c = profile(t_)
by_hand = np.stack([c[:, :1] * np.cos(th), c[:, :1] * np.sin(th),
                    np.repeat(c[:, 2:], th.size, 1)], axis=-1)
check_close(grid, by_hand, "revolution(profile) = (ρ cos θ, ρ sin θ, z)", atol=1e-12)
dc = profile.derivative()(t_)
n_hand = np.stack([dc[:, 2:] * np.cos(th), dc[:, 2:] * np.sin(th),
                   -np.repeat(dc[:, :1], th.size, 1)], axis=-1)
n_hand /= np.linalg.norm(n_hand, axis=-1, keepdims=True)
check_close(np.abs(np.sum(vase.normal(t_, th) * n_hand, axis=-1)), np.ones((9, 13)),
            "the library's normal lies along (−z′ cos θ, −z′ sin θ, ρ′)")
# a profile that stops at t = 0 (P0 = P1), one unit away from the axis
stall = revolution(sl.Bezier([[1.0, 0, 0], [1.0, 0, 0], [2.0, 0, 1.0], [1.5, 0, 2.0]]))
cross0 = np.cross(stall.derivative(1, 0)(0.0, th), stall.derivative(0, 1)(0.0, th))
check(np.allclose(cross0, 0.0) and np.allclose(np.linalg.norm(stall(0.0, th)[..., :2], axis=-1), 1.0),
      "ρ = 1 but ρ′ = z′ = 0: Q_t × Q_θ = 0 there too, so the normal can vanish off the axis, "
      "not only where ρ = 0")
check_equal(NR.subs({rho.diff(u): 0, z.diff(u): 0}), sp.zeros(3, 1),
            "exactly: ρ′ = z′ = 0 makes the normal vanish for any ρ");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Swept surfaces and their frames
#
# Sweeping carries a planar profile $(x(s), y(s))$ along a path $C(t)$ in a moving frame
# $(T, N, B)$: $Q(s, t) = C(t) + x(s)\,N(t) + y(s)\,B(t)$. Which frame?
#
# * **Frenet**: $N$ points to the centre of curvature. It is undefined where the curvature is
#   zero (a straight piece) and it spins when the path's torsion is large: the tube twists.
# * **Rotation-minimizing (RMF)**: start with any normal and carry it along with as little turning
#   about $T$ as possible (here by the double-reflection method). No twist, defined everywhere.
#
# Either way, a circular profile of radius $r$ gives a tube whose points stay at distance $r$
# from the path, perpendicular to it.

# %% slideshow={"slide_type": "subslide"}
path = sl.Bezier([[0, 0, 0], [2, 0, 0], [2, 2, 1], [0, 2, 3]])
circle = sl.NURBS.circle((0.0, 0.0), 0.3)


def twist(frame):
    """Total turn of the frame about the tangent."""
    T, N, B = sweep(circle, path, frame=frame).frame(
        np.linspace(0, 1, 400)
    )
    return np.abs(np.sum(np.diff(N, axis=0) * B[:-1], axis=1)).sum()


print(f"twist: rmf {twist('rmf'):.4f}, frenet {twist('frenet'):.3f}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
s_, tt = np.linspace(0, 1, 17), np.linspace(0, 1, 11)
ok = []
for frame in ("rmf", "frenet"):
    off = sweep(circle, path, frame=frame)(s_, tt) - path(tt)[None]
    ok.append(np.allclose(np.linalg.norm(off, axis=-1), 0.3)
              and np.allclose(np.sum(off * path.derivative()(tt)[None], axis=-1), 0.0, atol=1e-9))
check(all(ok), "both tubes stay at distance r = 0.3 from the path, perpendicular to it")
check(twist("rmf") < 0.01 < twist("frenet"), "the RMF turns less about the tangent than Frenet");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Try it: reshape a surface of revolution
#
# Drag the red profile points (left: the $(\rho, z)$ half-plane), shorten the sweep angle, and
# turn the view with *elevation* and *azimuth*. The surface is recomputed from the profile on
# every move.

# %% slideshow={"slide_type": "subslide"}
from splinelab.widgets.surfaces import SurfaceExplorer


def vase_from(points, angle):
    curve = sl.Bezier(
        np.column_stack(
            [points[:, 0], np.zeros(len(points)), points[:, 1]]
        )
    )
    return revolution(curve, angle=angle)


profile_points = [[1.0, 0.0], [1.8, 0.6], [0.3, 1.2], [0.9, 2.0]]
explorer = SurfaceExplorer(
    vase_from,
    profile_points,
    {"angle": (0.3, 2 * np.pi, 2 * np.pi, 0.01)},
    curve=sl.Bezier,
)
explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Demo: pull P1 outward (the belly grows), drag P0 onto the axis (rho = 0: a closed bottom; if
# the profile meets the axis at a slant the bottom is a cone tip with no tangent plane, if it
# leaves horizontally the bottom is smooth), then set the angle to pi to cut the vase open.

# %% slideshow={"slide_type": "skip"} tags=["check"]
# the explorer driven from the kernel, as the mouse and sliders would; restored afterwards
with explorer.restoring():
    view = (explorer.ax3d.elev, explorer.ax3d.azim)
    explorer.drag("P", 0, (0.0, 0.0))                        # the profile touches the axis...
    explorer.drag("P", 1, (1.8, 0.0))                        # ...and leaves it horizontally
    explorer.set_param("angle", np.pi)
    explorer.set_view(elev=60, azim=30)
    check(explorer.ax3d.elev == 60 and explorer.ax3d.azim == 30, "the view sliders turn the axes")
    check(np.allclose(explorer.surface(0.0, np.linspace(0, np.pi, 5)), 0.0),
          "P₀ on the axis: the bottom closes in a pole at the origin")
    # ρ(-z', ρ') with z' = 0: (0, 0, 1), pointing into the vase, found although Q_θ = 0 there
    check_close(explorer.surface.normal(0.0, np.array([0.0, 1.0, 3.0])), [[[0, 0, 1.0]] * 3],
                "leaving the axis horizontally, the pole still has the normal (0, 0, 1)", atol=1e-12)
    check(np.allclose(explorer.grid[:, -1, 1], 0.0, atol=1e-12) and "angle = 3.142" in explorer.readout_text,
          "angle π: the vase is cut open at θ = π")
    explorer.drag("P", 0, (1.0, 0.0))
    explorer.drag("P", 1, (1.8, 0.6))
    explorer.set_param("angle", 2 * np.pi)
    explorer.set_view(*view)
    check(np.allclose(explorer.surface(0.0, np.array([0.0])), [[1.0, 0, 0]]),
          "explorer back as it was");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. On the sphere $x = \cos v\cos u$, $y = \cos v\sin u$, $z = \sin v$, what is $|Q_u \times Q_v|$?
# 2. Why does the parametrization, not the shape, decide where normals are degenerate?
# 3. A torus is a surface of revolution. Of which curve, and where is its normal degenerate?
# 4. You sweep a square profile along a helix with the Frenet frame. What do you see, and
#    what does a rotation-minimizing frame change?

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Check yourself: answers
#
# <details><summary>Answers</summary>
#
# 1. $|\cos v|$ (the ellipsoid's $Q_u\times Q_v$ with $a = b = c = 1$); it is zero only at the poles.
# 2. The normal formula uses the partials of the map; a surface can be smooth where a map has
#    $Q_u = 0$ (the sphere's poles). Another map (for example a patch around the pole) has no
#    problem there.
# 3. Of a circle that does not meet the axis ($\rho > 0$ everywhere) and never stops
#    ($\rho'^2 + z'^2 > 0$): nowhere.
# 4. The helix has constant torsion: the Frenet square turns steadily about the path (a twisted
#    bar; for a helix the twist is what the frame does, not the shape). An RMF keeps the square's
#    sides as untwisted as the path allows.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
# the answers, checked
S = ellipsoid()
vs = np.linspace(-1.5, 1.5, 7)
cross = np.cross(S.derivative(1, 0)(0.3, vs), S.derivative(0, 1)(0.3, vs))
check_close(np.linalg.norm(cross, axis=1), np.abs(np.cos(vs)), "answer 1: |Q_u × Q_v| = |cos v|")
T_ = sl.surfaces.torus(major=2.0, minor=0.5)
uu, vv = np.linspace(0, 2 * np.pi, 60), np.linspace(0, 2 * np.pi, 60)    # a 60 × 60 grid
normal_length = np.linalg.norm(np.cross(T_.derivative(1, 0)(uu, vv), T_.derivative(0, 1)(uu, vv)),
                               axis=-1)
check_close(normal_length, np.broadcast_to(0.5 * (2 + 0.5 * np.cos(vv)), (60, 60)),
            "answer 3: |Q_u × Q_v| = r(R + r cos v) on a 60 × 60 grid (R = 2, r = 0.5)")
check(normal_length.min() >= 0.75, "so it never drops below r(R − r) = 0.75 > 0: the torus normal "
      "never degenerates");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# `exercises/surface_patches/surface_patches.ipynb`, task 2: compute a patch normal from its
# partial derivatives (and handle the case where one of them vanishes). Before you hand it in,
# run `nbgrader validate surface_patches.ipynb` in its folder.
