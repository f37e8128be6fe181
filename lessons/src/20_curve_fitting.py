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
# # 20 · Curve fitting: interpolation and least squares with B-splines
#
# **Objectives.** After this lesson you can
#
# 1. give data points parameters (uniform, chordal, centripetal) and say what each does;
# 2. place knots by averaging and set up the interpolation system, and explain why it is banded;
# 3. derive the normal equations of a least-squares fit and solve them with the ends fixed;
# 4. read an error-vs-control-points curve, and smooth noisy data with a penalty;
# 5. reproduce scipy's `make_interp_spline` and `make_lsq_spline` exactly.

# %% [markdown] slideshow={"slide_type": "notes"}
# Speaker notes: every lesson so far went from control points to a curve. Designers and
# scientists usually have the opposite problem: points measured or clicked, and a curve wanted
# through or near them. The whole lesson is one linear system in three flavours (square,
# overdetermined, penalized); spend the time on the choices that make it well posed
# (parameters, knots) and on the explorer. Source for the algorithms: Piegl and Tiller,
# The NURBS Book, chapter 9; for the smoothing penalty Eilers and Marx (1996).

# %% slideshow={"slide_type": "skip"}
# %matplotlib widget
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import NullFormatter
import sympy as sp
from scipy.interpolate import make_interp_spline, make_lsq_spline

import splinelab as sl
import splinelab.fit as fit
from splinelab.lesson import check, check_close, check_equal

T = np.linspace(0.0, 1.0, 600)


def small_figure(width=7.0, height=3.0):
    fig, ax = plt.subplots(figsize=(width, height), layout="constrained")
    fig.canvas.toolbar_visible = False
    fig.canvas.header_visible = False
    return fig, ax


# %% [markdown] slideshow={"slide_type": "slide"}
# ## The idea: run the construction backwards
#
# A B-spline is $C(u) = \sum_i N_{i,p}(u)\,P_i$: **linear** in its control points. Given data
# points $Q_0, \dots, Q_m$, choose
#
# 1. a parameter $\bar u_k$ for each point (where on $[0, 1]$ the curve should pass it),
# 2. a degree $p$ and a knot vector,
#
# and every condition "$C(\bar u_k) = Q_k$" is one row of a linear system
# $N P = Q$ with $N_{ki} = N_{i,p}(\bar u_k)$. As many control points as data points:
# a square system, **interpolation**. Fewer: more equations than unknowns, solved in the
# **least-squares** sense. The art is in steps 1 and 2.

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Step 1: parameters for the data
#
# Consecutive parameters are spaced like the chords raised to a power $\alpha$:
#
# $$\bar u_0 = 0,\qquad \bar u_k - \bar u_{k-1} \propto |Q_k - Q_{k-1}|^{\alpha},\qquad
# \bar u_m = 1,$$
#
# **uniform** $\alpha = 0$ (ignores the geometry), **centripetal** $\alpha = \tfrac12$,
# **chordal** $\alpha = 1$ (parameter ≈ arc length). The same three choices as for
# Catmull–Rom in lesson 12, and with the same effect.

# %% slideshow={"slide_type": "skip"}
def show_parametrizations(points):
    fig, axes = plt.subplots(1, 3, figsize=(7.0, 2.4), sharey=True, layout="constrained")
    fig.canvas.toolbar_visible = False
    fig.canvas.header_visible = False
    for ax, par in zip(axes, fit.PARAMETRIZATIONS, strict=True):
        ax.plot(*fit.interpolate(points, 3, parametrization=par)(T).T, lw=2)
        ax.plot(*points.T, "o", color="C3", ms=5)
        ax.set_title(par, fontsize=10)
        ax.set_aspect("equal")
    plt.show()


Q_turn = np.array([[0, 0], [1, 2], [1.3, 2.2], [1.5, 2.1], [5, 2], [6, 0.0]])
check(np.all(np.diff(Q_turn[:, 0]) > 0), "x increases along the 6 points, so consecutive points "
      "differ and all 3 parametrizations exist")

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Three parametrizations, the same six points
#
# Uniform parameters give the two short chords as much parameter time as the long ones: the
# curve rushes through them and **loops**. Chordal spacing does not loop, but it strays from
# the data: it dips below the lowest point in the first span, sags far below the data along
# the long chord and overshoots above them after it. Centripetal does neither here.

# %% slideshow={"slide_type": "fragment"}
show_parametrizations(Q_turn)

# %% slideshow={"slide_type": "skip"} tags=["check"]
def self_intersects(q):
    """Do two non-adjacent edges of the polyline q cross?"""
    a, d = q[:-1], np.diff(q, axis=0)
    i, j = np.triu_indices(len(a), 2)
    den = d[i, 0] * d[j, 1] - d[i, 1] * d[j, 0]
    w = a[j] - a[i]
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (w[:, 0] * d[j, 1] - w[:, 1] * d[j, 0]) / den
        r = (w[:, 0] * d[i, 1] - w[:, 1] * d[i, 0]) / den
    return bool(np.any((den != 0) & (s > 0) & (s < 1) & (r > 0) & (r < 1)))


check(self_intersects(np.array([[0, 0], [1, 1], [1, 0], [0, 1.0]])), "the detector finds a crossing")
check(not self_intersects(np.column_stack([T, T**2])), "and none on a parabola")
curves = {par: fit.interpolate(Q_turn, 3, parametrization=par)(T) for par in fit.PARAMETRIZATIONS}
check(self_intersects(curves["uniform"]), "uniform parameters: the interpolant loops")
check(not self_intersects(curves["centripetal"]) and curves["centripetal"][:, 1].min() > -1e-9,
      "centripetal: no loop, and it never dips below the lowest data point")
chord_lengths = np.linalg.norm(np.diff(Q_turn, axis=0), axis=1)
check_equal(np.flatnonzero(chord_lengths < 0.5).tolist(), [1, 2],
            "two short chords, Q₁Q₂ and Q₂Q₃ (" + ", ".join(f"{c:.2f}" for c in chord_lengths)
            + ")")
chordal, u_chordal = curves["chordal"], fit.parameters(Q_turn, "chordal")
check(not self_intersects(chordal), "chordal: no loop")
first, long_chord = chordal[T < u_chordal[1]], chordal[(T > u_chordal[3]) & (T < u_chordal[4])]
dip = first[first[:, 1].argmin()]
check(dip[1] < -0.5 and dip[0] < Q_turn[1, 0], f"chordal: in the first span it dips to "
      f"y = {dip[1]:.2f} (at x = {dip[0]:.2f}), below the lowest data point y = 0")
check(long_chord[:, 1].min() < 1.0 < Q_turn[3:5, 1].min(), "along the long chord it sags to "
      f"y = {long_chord[:, 1].min():.2f}, where both data points are at y ≥ 2")
after = chordal[T > u_chordal[4]]
check(after[:, 1].max() > Q_turn[:, 1].max() + 0.1, "after it, it overshoots to "
      f"y = {after[:, 1].max():.2f}, above every data point (highest {Q_turn[:, 1].max():g})")
chords = np.array([[0, 0], [3, 4], [3, 5], [3, 14.0]])           # chords 5, 1, 9
check_close(fit.parameters(chords, "chordal"), [0, 5 / 15, 6 / 15, 1],
            "chordal parameters of chords 5, 1, 9 are 0, 5/15, 6/15, 1")
check_close(fit.parameters(chords, "centripetal"),
            np.r_[0, np.cumsum(np.sqrt([5, 1, 9]))] / np.sqrt([5, 1, 9]).sum(),
            "centripetal parameters are the cumulative square roots of the chords");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Step 2: knots by averaging
#
# For $m + 1$ points and degree $p$ the knot vector has $m + p + 2$ knots: $p + 1$ zeros,
# $p + 1$ ones, and in between each knot the **average of $p$ consecutive parameters**
#
# $$u_{j+p} = \frac1p \sum_{i=j}^{j+p-1} \bar u_i,\qquad j = 1, \dots, m - p$$
#
# (The NURBS Book, eq. 9.8). Then every parameter lies where its own basis function is
# nonzero, $N_{k,p}(\bar u_k) \ne 0$ for every $k$ (the **Schoenberg–Whitney** condition),
# which for increasing parameters is exactly what makes the system solvable. In terms of the
# knots: $u_k \le \bar u_k \le u_{k+p+1}$, strict inside; at the two ends
# $\bar u_0 = u_0 = 0$ and $\bar u_m = u_{m+p+1} = 1$, and there $N_{0,p}$ and $N_{m,p}$ are 1.

# %% slideshow={"slide_type": "skip"} tags=["check"]
u_demo = np.array([0, 0.1, 0.3, 0.6, 0.8, 1.0])
kv_demo = fit.averaging_knots(u_demo, 3)
check_close(kv_demo, [0, 0, 0, 0, 1 / 3, 17 / 30, 1, 1, 1, 1],
            "averaging knots of ū = (0, .1, .3, .6, .8, 1): 1/3 = mean(.1,.3,.6), 17/30")
u_turn = fit.parameters(Q_turn, "centripetal")
kv_turn = fit.averaging_knots(u_turn, 3)
check(all(kv_turn[k] <= u_turn[k] <= kv_turn[k + 4] for k in range(len(u_turn))),
      "u_k ≤ ū_k ≤ u_(k+p+1) for every data point")
m_turn = len(u_turn) - 1
strict = [kv_turn[k] < u_turn[k] < kv_turn[k + 4] for k in range(len(u_turn))]
check(strict == [False] + [True] * (m_turn - 1) + [False],
      "the strict form u_k < ū_k < u_(k+p+1) holds inside and fails at both ends")
N_turn = fit.collocation_matrix(u_turn, kv_turn, 3)
check(np.all(np.diag(N_turn) > 0) and np.isclose(N_turn[0, 0], 1) and np.isclose(N_turn[-1, -1], 1)
      and abs(np.linalg.det(N_turn)) > 1e-6,
      "Schoenberg–Whitney: N_k,p(ū_k) ≠ 0 for all 6 points (1 at both ends), and N is invertible");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Step 3: the interpolation system is banded
#
# Row $k$ of $N$ holds the $p + 1$ basis functions that are nonzero at $\bar u_k$. Averaging
# puts $\bar u_k$ between $u_{k+1}$ and $u_{k+p}$, so the nonzeros sit within $p - 1$ places
# of the diagonal: for a cubic, at most **pentadiagonal** (2 diagonals each side).
# Elimination inside the band costs $O(m\,p^2)$ instead of $O(m^3)$, and needs no pivoting
# (the matrix is totally positive).

# %% slideshow={"slide_type": "skip"}
Q_walk = np.cumsum(np.random.default_rng(20).normal(size=(24, 2)), axis=0)
u_walk = fit.parameters(Q_walk, "centripetal")
N_walk = fit.collocation_matrix(u_walk, fit.averaging_knots(u_walk, 3), 3)
check(N_walk.shape == (24, 24), "N is square: one control point per data point")
check(np.allclose(N_walk.sum(axis=1), 1), "each row of N sums to 1 (partition of unity)")


def show_band(matrix):
    fig, ax = small_figure(2.8, 2.8)
    ax.spy(np.abs(matrix) > 1e-13, markersize=4)
    ax.set_title(f"N for {len(matrix)} points, cubic", fontsize=10)
    plt.show()

# %% slideshow={"slide_type": "fragment"}
show_band(N_walk)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(fit.bandwidth(N_walk, fit.BAND_RTOL), (2, 2),
            "the cubic interpolation matrix has 2 diagonals below and 2 above the main one")
spline_walk = fit.interpolate(Q_walk, 3, parametrization="centripetal")
check_close(spline_walk(u_walk), Q_walk, "the interpolant passes through all 24 points",
            atol=1e-12)
check_close(spline_walk.control_points, np.linalg.solve(N_walk, Q_walk),
            "the banded solve equals a dense solve of N P = Q", atol=1e-10);

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Fewer control points: least squares
#
# With fewer control points than data points, $N P = Q$ has more equations than unknowns.
# Ask for the smallest total squared error
# $E(P) = \sum_k |Q_k - C(\bar u_k)|^2 = \lVert Q - N P \rVert^2$; SymPy sets its gradient to
# zero (4 points, 3 unknowns, a general matrix):

# %% slideshow={"slide_type": "fragment"}
A = sp.Matrix(4, 3, lambda k, i: sp.Symbol(f"N_{k}{i}"))
c = sp.Matrix(sp.symbols("c0:3"))
y = sp.Matrix(sp.symbols("y0:4"))
E = ((y - A * c).T * (y - A * c))[0]
gradient = sp.Matrix([sp.diff(E, ci) for ci in c])
normal = 2 * (A.T * A * c - A.T * y)
sp.expand(gradient - normal)              # zero: ∇E = 2 (NᵀN c − Nᵀy)

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal(sp.expand(gradient), sp.expand(normal),
            "∇E = 2 (NᵀN c − Nᵀy): the minimum solves the normal equations NᵀN c = Nᵀy")
check_equal(sp.hessian(E, list(c)), 2 * A.T * A,
            "the Hessian is 2 NᵀN, the same at every c: E is quadratic in c");

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Keeping the ends, and where the knots go
#
# Designers want the fitted curve to start and end at the data. Fix $P_0 = Q_0$,
# $P_n = Q_m$, move their contribution to the right-hand side,
# $R_k = Q_k - N_{0}(\bar u_k) Q_0 - N_{n}(\bar u_k) Q_m$, and solve the normal equations for
# the inner points only (The NURBS Book §9.4.1).
#
# The knots must again give every span some data: with $d = \frac{m+1}{n-p+1}$, the knot
# $u_{p+j}$ sits between $\bar u_{i-1}$ and $\bar u_i$, $i = \lfloor j d \rfloor$, at the
# fraction $j d - i$ (eqs. 9.68–9.69).

# %% slideshow={"slide_type": "skip"} tags=["check"]
s_wave = np.linspace(0, 2 * np.pi, 400)
Q_wave = np.column_stack([np.cos(s_wave), np.sin(s_wave)]) * (1 + 0.3 * np.cos(5 * s_wave))[:, None]
u_wave = fit.parameters(Q_wave)
check(np.allclose(Q_wave[0], Q_wave[-1]), "the flower is closed, sampled once round")
lsq = fit.least_squares(Q_wave, 14, 3)
check(lsq.n_ctrl == 14 and lsq.knots.size == 18, "14 control points, 14 + 3 + 1 = 18 knots")
N_lsq = fit.collocation_matrix(u_wave, lsq.knots, 3)
residual = Q_wave - lsq(u_wave)
check_close(lsq([0.0, 1.0]), Q_wave[[0, -1]], "the least-squares curve keeps both end points")
check(np.abs(N_lsq[:, 1:-1].T @ residual).max() < 1e-10,
      "the residual is orthogonal to each of the 12 free basis functions (the normal equations)")
check(np.linalg.eigvalsh(N_lsq[:, 1:-1].T @ N_lsq[:, 1:-1]).min() > 1e-6,
      "here NᵀN of the 12 free points is positive definite: E has exactly one minimum, the fit")
kv_lsq = lsq.knots
check(all(np.any((u_wave >= a) & (u_wave < b)) for a, b in zip(kv_lsq[3:14], kv_lsq[4:15])),
      "every knot span of the eq. 9.68–9.69 knots holds data");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Error against the number of control points
#
# 400 samples of a five-lobed flower, fitted with 8 to 80 control points. The error falls
# fast: for a smooth curve and a cubic, doubling the control points divides the error by up to
# $2^4 = 16$ (the spans halve, and a cubic's error scales like the span to the fourth).

# %% slideshow={"slide_type": "skip"}
n_values = np.array([8, 10, 14, 20, 28, 40, 56, 80])
max_error = np.array([fit.fit_error(fit.least_squares(Q_wave, n, 3), Q_wave, u_wave).max()
                      for n in n_values])
check(max_error.shape == n_values.shape and np.all(max_error > 0),
      "one positive error per control-point count")


def show_error_curve():
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7.0, 3.0), layout="constrained")
    fig.canvas.toolbar_visible = False
    fig.canvas.header_visible = False
    ax1.loglog(n_values, max_error, "o-")
    ax1.set_xticks([8, 10, 20, 40, 80], labels=["8", "10", "20", "40", "80"])
    ax1.xaxis.set_minor_formatter(NullFormatter())            # no crowded 2×10¹, 3×10¹, …
    ax1.set_xlabel("control points"); ax1.set_ylabel("largest error")
    ax2.plot(*Q_wave.T, ".", ms=2, color="C3")
    ax2.plot(*fit.least_squares(Q_wave, 14, 3)(T).T, lw=1.5, label="14 points")
    ax2.plot(*fit.least_squares(Q_wave, 40, 3)(T).T, lw=1.5, label="40 points")
    ax2.set_aspect("equal"); ax2.legend(fontsize=8)
    plt.show()
    return ax1

# %% slideshow={"slide_type": "fragment"}
ax_error = show_error_curve()

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_equal([label.get_text() for label in ax_error.get_xticklabels()], ["8", "10", "20", "40", "80"],
            "the control-point axis is labelled 8, 10, 20, 40, 80")
check(isinstance(ax_error.xaxis.get_minor_formatter(), NullFormatter),
      "and its minor ticks carry no labels")
check(np.all(np.diff(max_error[2:]) < 0), "from 14 control points on, every step lowers the error")
check(max_error[-3] / max_error[-1] > 8, "from 40 to 80 control points the error drops more "
      f"than 8-fold ({max_error[-3] / max_error[-1]:.1f}×)");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Noisy data: smoothing with a penalty
#
# A close fit follows the noise. A **P-spline** (Eilers and Marx) charges $\lambda$ for a bent
# polygon, via second differences $(D_2P)_i = P_i - 2P_{i+1} + P_{i+2}$ ($\lambda = 0$: least
# squares; $\lambda \to \infty$: a straight polygon). Below every control point is free
# (`interpolate_ends=False`); by default `fit.smoothing`, like `fit.least_squares`, fixes the
# end control points at the end points:
#
# $$\lVert Q - N P\rVert^2 + \lambda\,\lVert D_2 P\rVert^2 \text{ minimal}
# \iff (N^\top N + \lambda D_2^\top D_2)\,P = N^\top Q .$$

# %% slideshow={"slide_type": "fragment"}
D2 = sp.Matrix(3, 5, lambda i, j: {0: 1, 1: -2, 2: 1}.get(j - i, 0))
D2.T * D2                       # the penalty matrix, 5 control points

# %% slideshow={"slide_type": "skip"} tags=["check"]
lam = sp.Symbol("lambda", nonnegative=True)
Pn = sp.Matrix(sp.symbols("p0:5"))
penalty = (D2 * Pn).T * (D2 * Pn)
check_equal(sp.Matrix([sp.diff(penalty[0], pi) for pi in Pn]), 2 * D2.T * D2 * Pn,
            "the penalty's gradient is 2 D₂ᵀD₂ P, which adds λ D₂ᵀD₂ to the normal matrix")
check_equal(D2.T * D2, sp.Matrix([[1, -2, 1, 0, 0], [-2, 5, -4, 1, 0], [1, -4, 6, -4, 1],
                                  [0, 1, -4, 5, -2], [0, 0, 1, -2, 1]]),
            "D₂ᵀD₂ is the banded (1, −4, 6, −4, 1) matrix, with the ends cut short")
check_close(np.array(D2, dtype=float), fit.difference_matrix(5, 2),
            "splinelab's difference matrix is the derived D₂")
line = sp.Matrix([2 + 3 * i for i in range(5)])
check_equal(D2 * line, sp.zeros(3, 1), "equally spaced points on a line cost nothing");

# %% slideshow={"slide_type": "skip"}
rng = np.random.default_rng(7)
x_noisy = np.linspace(0, 8, 60)
Q_noisy = np.column_stack([x_noisy, np.sin(x_noisy) + 0.15 * rng.normal(size=60)])
check(Q_noisy.shape == (60, 2), "60 noisy points in the plane")


def show_smoothing():
    fig, ax = small_figure(7.0, 2.8)
    ax.plot(*Q_noisy.T, ".", color="C3", ms=4)
    for lam_value in (0.0, 1.0, 1e4):
        curve = fit.smoothing(Q_noisy, 30, lam_value, interpolate_ends=False)
        ax.plot(*curve(T).T, lw=1.8, label=f"λ = {lam_value:g}")
    ax.legend(fontsize=8, ncols=3)
    plt.show()

# %% [markdown] slideshow={"slide_type": "subslide"}
# ### Three weights on the same noisy samples
#
# 60 noisy samples of a sine, 30 control points: $\lambda = 0$ follows the noise, $\lambda = 1$
# smooths it, $\lambda = 10^4$ is much flatter but not yet straight: it still bows by about a
# third of the sine's amplitude from its chord. Only $\lambda \to \infty$ gives a segment.

# %% slideshow={"slide_type": "fragment"}
show_smoothing()

# %% slideshow={"slide_type": "skip"} tags=["check"]
u_noisy = fit.parameters(Q_noisy)
smooth = {v: fit.smoothing(Q_noisy, 30, v, interpolate_ends=False) for v in (0.0, 1.0, 1e4)}
check_close(smooth[0.0].control_points,
            fit.least_squares(Q_noisy, 30, interpolate_ends=False).control_points,
            "λ = 0 is the least-squares fit (all control points free)", atol=1e-9)
rough = {v: np.abs(np.diff(s.control_points, n=2, axis=0)).max() for v, s in smooth.items()}
check(rough[0.0] > rough[1.0] > rough[1e4], "λ = 0, 1, 10⁴: the largest second difference of "
      "the control polygon shrinks")
ends = smooth[1e4]([0.0, 1.0])
along = smooth[1e4](T) - ends[0]
chord_dir = (ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0])
bow = np.abs(along[:, 0] * chord_dir[1] - along[:, 1] * chord_dir[0]).max()
check(0.2 < bow < 0.5, f"λ = 10⁴ is not straight: it bows {bow:.2f} from its chord, on data of "
      "amplitude 1")
truth = np.sin(smooth[1.0](u_noisy)[:, 0])
check(np.abs(smooth[1.0](u_noisy)[:, 1] - truth).max()
      < np.abs(smooth[0.0](u_noisy)[:, 1] - np.sin(smooth[0.0](u_noisy)[:, 0])).max(),
      "λ = 1 lies closer to the noise-free sine than the plain fit does");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Drag the data
#
# Drag the red points: blue is the fit, green its control polygon, orange the errors
# $Q_k - C(\bar u_k)$. Try each method, parametrization, number of control points and $\lambda$.

# %% slideshow={"slide_type": "-"}
from splinelab.widgets import FitExplorer

explorer = FitExplorer(figsize=(6.5, 3.2))
explorer

# %% [markdown] slideshow={"slide_type": "notes"}
# Things to try live: interpolate, then drag one point far away: the whole curve wiggles
# (global method), while least squares with few control points barely moves. Switch to
# uniform parameters and bunch three points together to make the loop. In smoothing, slide
# log λ from −4 to 4 and watch the polygon straighten.

# %% slideshow={"slide_type": "skip"} tags=["check"]
e = explorer
with e.restoring():
    e.controls["method"].value = "interpolate"
    check(e.errors.max() < 1e-12, "interpolate: every orange error segment has length 0")
    e.drag("data", 5, e.values("data")[5] + (0.0, 1.5))
    check_close(e.curve(e.params), e.values("data"), "after a drag the interpolant still passes "
                "through the moved point", atol=1e-12)
    e.controls["method"].value = "least squares"
    e.controls["n_ctrl"].value = 5
    check(e.curve.n_ctrl == 5, "the slider sets 5 control points")
    check("5 control points" in e.readout_text and e.errors.max() > 0.1
          and f"largest error = {e.errors.max():.4f}" in e.readout_text,
          "least squares with 5 control points misses points, and the readout gives the largest "
          "error")
    e.controls["method"].value = "smoothing"
    e.controls["log_lam"].value = 4.0
    check("λ = 1e+04" in e.readout_text, "the readout shows λ = 1e+04")
    check(np.abs(np.diff(e.curve.control_points, n=2, axis=0)).max() < 0.05,
          "smoothing with λ = 10⁴: every second difference of the control polygon is below 0.05")

# %% [markdown] slideshow={"slide_type": "slide"}
# ## The same curves as scipy
#
# `scipy.interpolate.make_interp_spline(u, Q, k, t=knots)` and
# `make_lsq_spline(u, Q, knots, k)` solve the same systems. Given the same parameters and
# knots they return the same splines; scipy's default interpolation knots ("not-a-knot")
# differ from averaging, so there the curves differ too.

# %% slideshow={"slide_type": "fragment"}
ours = fit.interpolate(Q_walk, 3, parametrization="centripetal")
theirs = make_interp_spline(u_walk, Q_walk, k=3, t=ours.knots)
free = fit.least_squares(Q_wave, 14, 3, interpolate_ends=False)
theirs_lsq = make_lsq_spline(u_wave, Q_wave, free.knots, k=3)
not_a_knot = make_interp_spline(u_walk, Q_walk, k=3)
print(f"interpolation:  {np.abs(ours(T) - theirs(T)).max():.1e}")
print(f"least squares:  {np.abs(free(T) - theirs_lsq(T)).max():.1e}")
print(f"not-a-knot vs averaging: {np.abs(ours(T) - not_a_knot(T)).max():.2f}")

# %% slideshow={"slide_type": "skip"} tags=["check"]
check_close(ours(T), theirs(T), "interpolation = scipy's make_interp_spline on the same knots",
            atol=1e-10)
check_close(free(T), theirs_lsq(T), "free-end least squares = scipy's make_lsq_spline",
            atol=1e-10)
check_close(fit.interpolate(Q_walk, 3, params=u_walk, knots=not_a_knot.t)(T), not_a_knot(T),
            "with scipy's not-a-knot knots, splinelab gives scipy's default curve", atol=1e-10)
check(np.abs(ours(T) - not_a_knot(T)).max() > 1e-3, "the two knot choices give different curves")
check(isinstance(ours, sl.BSpline), "fits are ordinary splinelab BSpline curves");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Check yourself
#
# 1. 30 points, a cubic interpolant: how many control points and knots?
# 2. Why must consecutive points not coincide for chordal parameters?
# 3. 10 control points, ends fixed: how many unknowns in the normal equations?
# 4. What does the P-spline become as $\lambda \to \infty$, and why?
#
# <details><summary>Answers</summary>
#
# 1. 30 control points and $30 + 3 + 1 = 34$ knots (4 zeros, 26 averages, 4 ones).
# 2. The chord is 0, so the two points get the same parameter, two rows of $N$ are equal and
#    $N$ is singular. The system is still consistent (both rows ask for the same point), but it
#    no longer fixes the control points: infinitely many curves fit. (And chordal parameters
#    would divide by that zero chord.)
# 3. 8: $P_1, \dots, P_8$; $P_0$ and $P_9$ are the end data points.
# 4. The least-squares fit whose control points lie equally spaced on a line (the only
#    polygons with zero second differences), so the curve runs along a straight segment, placed
#    by least squares.
#
# </details>

# %% slideshow={"slide_type": "skip"} tags=["check"] jupyter={"outputs_hidden": true}
q30 = np.cumsum(np.random.default_rng(30).uniform(0.5, 1, (30, 2)), axis=0)
c30 = fit.interpolate(q30, 3)
check((c30.n_ctrl, c30.knots.size) == (30, 34), "answer 1: 30 control points, 34 knots")
ten = fit.least_squares(Q_wave, 10, 3)
N_ten, r_ten = fit.collocation_matrix(u_wave, ten.knots, 3), Q_wave - ten(u_wave)
check(np.allclose(ten.control_points[[0, -1]], Q_wave[[0, -1]])
      and np.abs(N_ten[:, 1:-1].T @ r_ten).max() < 1e-10
      and np.abs(N_ten[:, [0, -1]].T @ r_ten).max() > 1e-3,
      "answer 3: the ends are the data's ends and the normal equations hold for the 8 inner "
      "points only: 8 unknowns")
u_twice = np.array([0, 0.2, 0.4, 0.4, 0.7, 1.0])            # two points with one parameter
N_twice = fit.collocation_matrix(u_twice, fit.averaging_knots(u_twice, 3), 3)
Q_twice = Q_turn.copy()
Q_twice[3] = Q_twice[2]
check(np.linalg.matrix_rank(N_twice) == 5
      and np.linalg.matrix_rank(np.column_stack([N_twice, Q_twice])) == 5,
      "answer 2: a repeated parameter makes N singular (rank 5 of 6), and with the same point "
      "twice the system is consistent")
flat = fit.smoothing(Q_noisy, 30, 1e10, interpolate_ends=False)
check(np.abs(np.diff(flat.control_points, n=2, axis=0)).max() < 1e-4,
      "answer 4: at λ = 10¹⁰ the control points are (numerically) equally spaced on a line");

# %% [markdown] slideshow={"slide_type": "slide"}
# ## Exercise
#
# The exercise `curve_fitting` (your released copy: `exercises/curve_fitting/curve_fitting.ipynb`):
# compute chordal and centripetal parameters, averaging knots, the interpolation system and the
# least-squares fit with fixed ends, with numpy only.
