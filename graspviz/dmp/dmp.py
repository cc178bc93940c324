"""A discrete dynamic movement primitive in seed 001's printed form: :class:`DMP`.

The transformation system, exactly as seed 001 (Sec. II-C) prints it, one per dimension:

    ddy = alpha_z (beta_z tau^-2 (g - y) - tau^-1 dy) + a tau^-2 f(x, theta_1:N)

i.e. ``tau^2 ddy = alpha_z (beta_z (g - y) - tau dy) + a f(x)``, with ``y`` the state,
``g`` the goal, ``tau`` the time scale (seconds: the movement's duration), ``a = g - y_0``
the amplitude and the shaping function ``f(x) = sum_i psi_i(x) theta_i / sum_j psi_j(x)``
(:mod:`graspviz.dmp.basis`) of the phase ``x`` of the canonical system
``tau dx/dt = -alpha_x x`` (:mod:`graspviz.dmp.canonical`, which says why not the printed
``dx/dt = -tau x``). Defaults: ``alpha_z = 25``, ``beta_z = alpha_z / 4`` (critically
damped), ``alpha_x = ln 100``.

Which variant is this? Relation to Ijspeert et al. (2013)
---------------------------------------------------------
Ijspeert, Nakanishi, Hoffmann, Pastor and Schaal (2013, Neural Computation 25, Eqs. 2.1-2.6)
write ``tau dz = alpha_z (beta_z (g - y) - z) + f``, ``tau dy = z`` with
``f(x) = sum psi_i w_i / sum psi_i * x (g - y_0)``. Substituting ``z = tau dy`` gives
``tau^2 ddy = alpha_z (beta_z (g - y) - tau dy) + f``: the same spring-damper and the same
amplitude scaling ``a = g - y_0``. The one difference is the factor ``x`` in Ijspeert's
forcing term, which seed 001 does not print. Without it the normalised forcing term does
not vanish as ``x -> 0`` but tends to ``f(0)``, a mix of the last few weights, so the
system settles at ``g + a f(0) / (alpha_z beta_z)`` rather than at ``g``; fitted to a
demonstration that ends at rest, ``f`` is close to zero at the end (the fit's forcing
target is zero there), and the tests check that a changed goal is reached within ``1e-3``
of the amplitude at ``t = tau``; lesson 05 measures the drift after it. graspviz keeps the
printed form. Other libraries differ again: the ``DMP`` class of ``movement_primitives``
(0.9) multiplies its forcing term by ``x`` but not by ``g - y_0`` (a changed goal does not
rescale the learned shape), and Pastor et al.
(2009) / Hoffmann et al. (2009) add a ``-beta_z (g - y_0) x`` term to the spring (the
``smooth_scaling`` option there), which behaves differently when the goal moves far or
``g = y_0``.

Start equal to goal
-------------------
With ``g = y_0`` the amplitude ``a`` is zero, so the forcing term is switched off
(multiplied by zero, never divided by it): starting at rest at the goal, the DMP stays
there exactly, whatever its weights. The demonstrated shape is then lost, a known property
of this form (Ijspeert et al. 2013, Sec. 2.1.4). A *demonstration* whose end equals its
start in some dimension cannot set that dimension's weights through ``a``; :meth:`DMP.fit`
fits them with ``a = 1`` (the weights then hold the forcing in the data's own units) and
says so in :attr:`DMP.notes`.

Fitting and integration
-----------------------
:meth:`DMP.fit` takes one demonstration ``y (T, D)`` at times ``t (T,)``, sets
``y_0 = y[0]``, ``g = y[-1]``, ``tau = t[-1] - t[0]``, differentiates it in normalised
time ``s = (t - t_0) / tau`` (second-order finite differences, ``numpy.gradient``), forms
the forcing target ``f_target = (y'' - alpha_z (beta_z (g - y) - y')) / a`` (primes:
``d/ds``) and solves the linear least-squares problem ``Phi theta = f_target`` for the
weights of all basis functions at once (``Phi`` the normalised basis at the samples' phases;
a ridge of ``1e-10`` times the mean diagonal of ``Phi^T Phi`` keeps it well posed). This is
global regression, a choice: Ijspeert et al. also describe locally weighted regression.
:meth:`DMP.rollout` integrates the system in normalised time with the classical fourth-order
Runge-Kutta method and the phase in closed form, so a rollout with ``tau = 2`` samples the
``tau = 1`` rollout at half the time, to rounding.

Step size and stability
-----------------------
Explicit RK4 is stable for ``h lambda`` inside its stability region only (on the negative
real axis down to about -2.785; on the imaginary axis to about 2.83), where ``lambda``
are the eigenvalues of the spring-damper in normalised time, ``s^2 + alpha_z s +
alpha_z beta_z = 0`` (``-alpha_z / 2``, twice, when critically damped). Sampled coarsely
(2 or 3 samples) or stiff (``alpha_z = 1000``), the printed system would explode (to
``1e114`` at the default 101 samples). graspviz therefore chooses the integration step
from the stiffness: every sample interval ``h`` is split into ``ceil(h |lambda|_max /
RK4_STEP_BOUND)`` RK4 sub-steps (``RK4_STEP_BOUND = 1``, well inside the region, a
choice), and the rollout is returned at the requested samples only. Memory is bounded:
the sub-steps times ``n_basis + n_dims`` may not exceed :data:`MAX_STEP_CELLS` (each float
array of the integration is then at most 80 MB), and a rollout that overflows (a NaN or
infinity anywhere, e.g. from ``|goal - y0|`` near ``1e308``) raises an
:class:`~graspviz.errors.InputError` instead of returning it.
"""

from __future__ import annotations

import numpy as np

from .._checks import check_array, check_int, check_real, short_repr
from ..errors import InputError
from .basis import WIDTH_FACTOR, GaussianBasis
from .canonical import DEFAULT_ALPHA_X, CanonicalSystem
from .trajectory import Trajectory

__all__ = ["DEFAULT_ALPHA_Z", "DEFAULT_BASIS", "DMP", "MAX_DIMS", "MAX_STEPS", "MAX_STEP_CELLS",
           "MAX_TAU", "MIN_TAU", "RK4_STEP_BOUND", "substeps"]

#: Basis functions per dimension by default.
DEFAULT_BASIS = 30
#: Spring constant ``alpha_z`` by default (``beta_z = alpha_z / 4``: critically damped).
DEFAULT_ALPHA_Z = 25.0
#: Largest number of dimensions of one DMP.
MAX_DIMS = 1000
#: Largest number of samples of a demonstration or a rollout.
MAX_STEPS = 1_000_000
#: Relative ridge on ``Phi^T Phi``.
RIDGE = 1e-10
#: Largest ``steps x (n_basis + n_dims)`` of one fit or rollout (RK4 sub-steps included):
#: every float array of the computation then holds at most 1e7 numbers (80 MB).
MAX_STEP_CELLS = 10_000_000
#: Shortest and longest time scale ``tau`` (a demonstration's duration, a rollout's), s.
MIN_TAU, MAX_TAU = 1e-3, 1e6
#: Largest ``h |lambda|`` of one RK4 sub-step (normalised time; RK4's stability region
#: reaches about 2.785 on the negative real axis): a choice, see the module docstring.
RK4_STEP_BOUND = 1.0


class DMP:
    """A ``D``-dimensional DMP in seed 001's printed form (see the module docstring).

    Parameters
    ----------
    n_dims : int
        ``D``, 1 to :data:`MAX_DIMS`.
    n_basis : int
        Gaussian basis functions per dimension, 1 to 1000 (default 30).
    alpha_z, beta_z : float
        Spring-damper gains, in ``(0, 1000]`` (default 25 and ``alpha_z / 4``).
    alpha_x : float
        Phase decay rate, in ``(0, 100]`` (default ``ln 100``).
    canonical : CanonicalSystem, optional
        A canonical system to share with other DMPs (default: a new one with ``alpha_x``;
        given, it overrides ``alpha_x``).
    width_factor : float
        Basis width rule (:mod:`graspviz.dmp.basis`).

    Attributes
    ----------
    weights : ndarray, shape (n_basis, D)
        ``theta``; zero until :meth:`fit`.
    y0, goal : ndarray, shape (D,)
        The demonstration's start and end (zero until fitted).
    tau : float
        The demonstration's duration, s (1 until fitted).
    n_steps : int
        The demonstration's number of samples (101 until fitted): a rollout's default.
    notes : tuple of str
        What the fit did that a user should know.
    """

    def __init__(self, n_dims: int, n_basis: int = DEFAULT_BASIS,
                 alpha_z: float = DEFAULT_ALPHA_Z, beta_z: float | None = None,
                 alpha_x: float = DEFAULT_ALPHA_X, *, canonical: CanonicalSystem | None = None,
                 width_factor: float = WIDTH_FACTOR) -> None:
        self.n_dims = check_int("n_dims", n_dims, 1, MAX_DIMS)
        self.alpha_z = check_real("alpha_z", alpha_z, 0.0, 1000.0, low_open=True)
        self.beta_z = (self.alpha_z / 4.0 if beta_z is None
                       else check_real("beta_z", beta_z, 0.0, 1000.0, low_open=True))
        if canonical is not None and not isinstance(canonical, CanonicalSystem):
            raise InputError(f"canonical must be a CanonicalSystem, got {short_repr(canonical)}",
                             "canonical", canonical)
        self.canonical = canonical if canonical is not None else CanonicalSystem(alpha_x)
        self.basis = GaussianBasis(n_basis, self.canonical.alpha_x, width_factor)
        self.weights = np.zeros((self.n_basis, self.n_dims))
        self.y0 = np.zeros(self.n_dims)
        self.goal = np.zeros(self.n_dims)
        self.tau = 1.0
        self.n_steps = 101
        self.notes: tuple[str, ...] = ()
        self.fitted = False

    def __repr__(self) -> str:
        return (f"DMP(n_dims={self.n_dims}, n_basis={self.n_basis}, alpha_z={self.alpha_z:g}, "
                f"beta_z={self.beta_z:g}, alpha_x={self.alpha_x:.4g}, fitted={self.fitted})")

    @property
    def n_basis(self) -> int:
        return self.basis.n_basis

    @property
    def alpha_x(self) -> float:
        return self.canonical.alpha_x

    # -- the forcing term ------------------------------------------------------------------
    def forcing(self, x: np.ndarray) -> np.ndarray:
        """``f(x)`` (before the amplitude ``a``), shape ``x.shape + (D,)``."""
        return self.basis.forcing(x, self.weights)

    def _check_vector(self, name: str, value, default: np.ndarray) -> np.ndarray:
        if value is None:
            return default.copy()
        v = check_array(name, value)
        if v.shape == () and self.n_dims == 1:
            v = v.reshape(1)
        if v.shape != (self.n_dims,):
            raise InputError(f"{name} must have shape ({self.n_dims},), got {v.shape}",
                             name, value)
        return v

    # -- learning ----------------------------------------------------------------------------
    def forcing_target(self, t: np.ndarray, y: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The demonstration's phase ``(T,)``, forcing target ``(T, D)`` and the amplitude
        used ``(D,)`` (see the module docstring); ``t`` and ``y`` as in :meth:`fit`."""
        t, y = self._check_demo(t, y)
        tau = float(t[-1] - t[0])
        s = (t - t[0]) / tau
        yd = np.gradient(y, s, axis=0, edge_order=2)
        ydd = np.gradient(yd, s, axis=0, edge_order=2)
        g, y0 = y[-1], y[0]
        a = g - y0
        scale = np.maximum(np.ptp(y, axis=0), 1.0)
        a = np.where(np.abs(a) <= 1e-12 * scale, 1.0, a)
        f = (ydd - self.alpha_z * (self.beta_z * (g - y) - yd)) / a
        return self.canonical.phase_of_progress(s), f, a

    def _check_demo(self, t, y) -> tuple[np.ndarray, np.ndarray]:
        t = check_array("t", t)
        if t.ndim != 1 or not 3 <= t.size <= MAX_STEPS:
            raise InputError(f"t must have shape (T,) with T in [3, {MAX_STEPS}], got shape "
                             f"{t.shape}", "t", t)
        if np.any(np.diff(t) <= 0):
            k = int(np.flatnonzero(np.diff(t) <= 0)[0])
            raise InputError(f"t must increase strictly (s), but t[{k + 1}] = {t[k + 1]:.6g} "
                             f"<= t[{k}] = {t[k]:.6g}", "t", t)
        with np.errstate(over="ignore"):
            duration = float(t[-1] - t[0])
        if not MIN_TAU <= duration <= MAX_TAU:
            raise InputError(f"t must span [{MIN_TAU:g}, {MAX_TAU:g}] s (the duration tau), "
                             f"got t[-1] - t[0] = {duration:.6g} s", "t", t)
        cells = t.size * (self.n_basis + self.n_dims)
        if cells > MAX_STEP_CELLS:
            raise InputError(f"T x (n_basis + n_dims) = {t.size} x {self.n_basis + self.n_dims}"
                             f" = {cells} is more than MAX_STEP_CELLS = {MAX_STEP_CELLS}: use "
                             "fewer samples or basis functions", "t", t)
        y = check_array("y", y)
        if y.ndim == 1 and self.n_dims == 1:
            y = y[:, None]
        if y.shape != (t.size, self.n_dims):
            raise InputError(f"y must have shape ({t.size}, {self.n_dims}) (T samples of "
                             f"{self.n_dims} dimension(s)), got {y.shape}", "y", y)
        return t, y

    def fit(self, t: np.ndarray, y: np.ndarray) -> DMP:
        """Learn the weights from one demonstration (see the module docstring).

        Parameters
        ----------
        t : ndarray, shape (T,)
            Seconds, strictly increasing, ``T >= 3``.
        y : ndarray, shape (T, D)
            Positions (any unit); ``(T,)`` accepted when ``D = 1``.

        Returns
        -------
        DMP
            ``self``, with ``weights``, ``y0``, ``goal``, ``tau`` and ``n_steps`` set.
        """
        t, y = self._check_demo(t, y)
        with np.errstate(over="ignore", invalid="ignore"):
            x, f, a = self.forcing_target(t, y)
            Phi = self.basis.normalised(x)
            A = Phi.T @ Phi
            A += RIDGE * max(float(np.trace(A)) / self.n_basis, 1e-300) * np.eye(self.n_basis)
            weights = np.linalg.solve(A, Phi.T @ f) if np.all(np.isfinite(f)) else f[:1]
        if not np.all(np.isfinite(weights)):
            raise InputError(f"the demonstration's forcing target overflows (not finite): its "
                             f"values or their second derivatives are too large (max |y| = "
                             f"{np.abs(y).max():.3g})", "y", y)
        self.weights = weights
        self.y0, self.goal = y[0].copy(), y[-1].copy()
        self.tau = float(t[-1] - t[0])
        self.n_steps = int(t.size)
        flat = np.flatnonzero(np.abs(y[-1] - y[0]) <= 1e-12 * np.maximum(np.ptp(y, axis=0), 1.0))
        self.notes = ((f"dimension(s) {flat.tolist()} end where they start: fitted with a = 1 "
                       "(with g = y0 in a rollout their forcing is off)",) if flat.size else ())
        self.fitted = True
        return self

    # -- generating --------------------------------------------------------------------------
    def time_grid(self, tau: float | None = None, dt: float | None = None,
                  n_steps: int | None = None) -> tuple[np.ndarray, float]:
        """The rollout's sample times ``(n_steps,)`` s and ``tau`` (see :meth:`rollout`)."""
        tau = self.tau if tau is None else check_real("tau", tau, MIN_TAU, MAX_TAU, unit="s")
        if n_steps is not None:
            n_steps = check_int("n_steps", n_steps, 2, MAX_STEPS)
        if dt is not None:
            dt = check_real("dt", dt, 0.0, tau, unit="s", low_open=True)
            if n_steps is None:
                n_steps = int(round(tau / dt)) + 1
                if n_steps > MAX_STEPS:
                    raise InputError(f"tau / dt = {tau / dt:.6g} steps is more than "
                                     f"{MAX_STEPS}", "dt", dt)
        else:
            n_steps = self.n_steps if n_steps is None else n_steps
            dt = tau / (n_steps - 1)
        return np.arange(n_steps) * dt, tau

    def rollout(self, y0: np.ndarray | None = None, goal: np.ndarray | None = None,
                tau: float | None = None, dt: float | None = None,
                n_steps: int | None = None) -> Trajectory:
        """Generate a movement from ``y0`` to ``goal`` lasting about ``tau`` seconds.

        Parameters
        ----------
        y0, goal : ndarray, shape (D,), optional
            Start (at rest) and goal; default the demonstration's.
        tau : float, optional
            Time scale, s, in ``[MIN_TAU, MAX_TAU]`` = ``[1e-3, 1e6]``; default the
            demonstration's duration.
        dt : float, optional
            Sample spacing, s, in ``(0, tau]``; default ``tau / (n_steps - 1)``.
        n_steps : int, optional
            Samples, 2 to 1e6; default ``round(tau / dt) + 1`` with ``dt``, else the
            demonstration's. Both given: ``n_steps`` samples ``dt`` apart (past ``tau`` if
            ``(n_steps - 1) dt > tau``, to watch the system settle).

        Returns
        -------
        Trajectory
            ``t`` from 0, ``y``, ``yd``, ``ydd`` ``(n_steps, D)`` and the phase ``x``.

        Raises
        ------
        InputError
            A value out of its range; more than :data:`MAX_STEP_CELLS` cells of work
            (``substeps`` times ``n_basis + n_dims``); a rollout that is not finite.
        """
        y0 = self._check_vector("y0", y0, self.y0)
        g = self._check_vector("goal", goal, self.goal)
        t, tau = self.time_grid(tau, dt, n_steps)
        return self.integrate(y0, g, t, tau)

    def integrate(self, y0: np.ndarray, g: np.ndarray, t: np.ndarray, tau: float
                  ) -> Trajectory:
        """Integrate from ``y0 (D,)`` at rest towards ``g (D,)`` at the times ``t (T,)``
        (from 0, s) with time scale ``tau`` (s): :meth:`rollout` without the value checks.

        Each sample interval is split into :func:`substeps` RK4 steps (see the module
        docstring). Raises :class:`~graspviz.errors.InputError` for more than
        :data:`MAX_STEP_CELLS` cells of work or a result that is not finite.
        """
        with np.errstate(over="ignore", invalid="ignore"):
            a = g - y0
        az, bz = self.alpha_z, self.beta_z
        s = t / tau
        m = substeps(az, bz, np.diff(s))
        idx = np.concatenate([[0], np.cumsum(m)])
        n = int(idx[-1]) + 1
        cells = n * (self.n_basis + self.n_dims)
        if cells > MAX_STEP_CELLS:
            raise InputError(
                f"this rollout needs {n} RK4 steps ({t.size} samples, up to {int(m.max())} "
                f"sub-steps each for stability with alpha_z = {az:g}, beta_z = {bz:g}) and "
                f"steps x (n_basis + n_dims) = {cells} is more than MAX_STEP_CELLS = "
                f"{MAX_STEP_CELLS}: use fewer samples, a shorter span (n_steps dt / tau) or "
                "fewer basis functions", "n_steps", t.size)
        if n > t.size:  # the sub-step grid: each interval cut into m equal parts
            start = np.repeat(idx[:-1], m)
            frac = (np.arange(n - 1) - start) / np.repeat(m, m)
            s_fine = np.append(np.repeat(s[:-1], m) + frac * np.repeat(np.diff(s), m), s[-1])
        else:
            s_fine = s
        with np.errstate(over="ignore", invalid="ignore"):
            Z, F = self._rk4(y0, g, a, s_fine)
            Z, F = Z[idx], F[idx]
            Y = Z[:, 0, :] + g
            V = Z[:, 1, :]
            acc = az * (bz * (g - Y) - V) + F
            yd, ydd = V / tau, acc / tau ** 2
        for name, arr in (("y", Y), ("yd", yd), ("ydd", ydd)):
            if not np.all(np.isfinite(arr)):
                k = int(np.flatnonzero(~np.all(np.isfinite(arr.reshape(len(arr), -1)),
                                               axis=1))[0])
                raise InputError(
                    f"the rollout is not finite ({name} overflows at sample {k} of "
                    f"{len(arr)}): the start, goal, weights or tau are too extreme (max |y0| "
                    f"= {np.abs(y0).max():.3g}, max |goal| = {np.abs(g).max():.3g}, tau = "
                    f"{tau:.3g} s)", name, arr)
        return Trajectory(t=t, y=Y, yd=yd, ydd=ydd, x=self.canonical.phase_of_progress(s))

    def _rk4(self, y0: np.ndarray, g: np.ndarray, a: np.ndarray, s: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray]:
        """RK4 at the normalised times ``s (S,)``: the states ``(S, 2, D)`` of ``(y - g, y')``
        and the amplitude-scaled forcing ``a f`` ``(S, D)``."""
        az, bz = self.alpha_z, self.beta_z
        h = np.diff(s)
        # forcing at every sample and half step (the phase is exact; no integration error)
        s_half = s[:-1] + 0.5 * h
        F = a * self.forcing(self.canonical.phase_of_progress(s))
        F_half = a * self.forcing(self.canonical.phase_of_progress(s_half))
        # classical RK4 of z' = A z + B a f with z = (y - g, y'): the system is linear, so
        # one step is z_{k+1} = M z_k + N_a F_k + N_m F_{k+1/2} + N_b F_{k+1}, with the
        # step's matrices computed once per step length (the same numbers as stage by stage)
        A = np.array([[0.0, 1.0], [-az * bz, -az]])
        M, Na, Nm, Nb = _rk4_linear(A, h)
        U = (Na[:, :, None] * F[:-1, None, :] + Nm[:, :, None] * F_half[:, None, :]
             + Nb[:, :, None] * F[1:, None, :])
        n = s.size
        Z = np.empty((n, 2, self.n_dims))
        z = np.vstack([y0 - g, np.zeros(self.n_dims)])
        Z[0] = z
        for k in range(n - 1):
            z = M[k] @ z + U[k]
            Z[k + 1] = z
        return Z, F


def substeps(alpha_z: float, beta_z: float, h: np.ndarray) -> np.ndarray:
    """RK4 sub-steps ``(S,)`` (ints >= 1) of the sample intervals ``h (S,)`` (normalised
    time): ``ceil(h |lambda|_max / RK4_STEP_BOUND)``, with ``lambda`` the roots of
    ``s^2 + alpha_z s + alpha_z beta_z`` (see the module docstring)."""
    disc = alpha_z * alpha_z - 4.0 * alpha_z * beta_z
    # real roots: the larger magnitude is (alpha_z + sqrt(disc)) / 2; complex: sqrt(a b)
    rho = (alpha_z + np.sqrt(disc)) / 2.0 if disc >= 0 else np.sqrt(alpha_z * beta_z)
    steps = np.asarray(h, dtype=float) * rho / RK4_STEP_BOUND
    return np.maximum(1, np.ceil(steps * (1.0 - 1e-12))).astype(np.int64)


def _rk4_linear(A: np.ndarray, h: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One classical Runge-Kutta step of ``z' = A z + B u`` (``B = (0, 1)``, ``u`` sampled at
    the step's start, middle and end) as matrices: ``M (S, 2, 2)`` and ``N_a, N_m, N_b
    (S, 2)`` for step lengths ``h (S,)``."""
    eye = np.eye(2)
    B = np.array([0.0, 1.0])
    hA = h[:, None, None] * A  # (S, 2, 2)
    hA2 = hA @ hA
    hA3 = hA2 @ hA
    M = eye + hA + hA2 / 2.0 + hA3 / 6.0 + hA3 @ hA / 24.0
    # the forcing's weights, from the stages k1..k4 with z = 0 and one input at a time
    hB = h[:, None] * B  # (S, 2)
    Ah = np.einsum("sij,sj->si", hA, hB)       # h^2 A B
    A2h = np.einsum("sij,sj->si", hA2, hB)     # h^3 A^2 B
    A3h = np.einsum("sij,sj->si", hA3, hB)     # h^4 A^3 B
    # z+ = z + h/6 (k1 + 2 k2 + 2 k3 + k4) with z = 0, collecting each input's terms
    Na = (hB + Ah + A2h / 2.0 + A3h / 4.0) / 6.0
    Nm = (4.0 * hB + 2.0 * Ah + A2h / 2.0) / 6.0
    Nb = hB / 6.0
    return M, Na, Nm, Nb
