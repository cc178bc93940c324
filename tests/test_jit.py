"""The optional-njit shim (graspviz._jit): numba's njit when it imports, else the identity,
so one source serves both."""

import math

import numpy as np

from graspviz import _jit


def _kernel(x: np.ndarray) -> float:
    s = 0.0
    for v in x:
        s += math.sin(v)
    return s


def test_with_numba_njit_compiles_and_keeps_the_python_source():
    assert _jit.COMPILED
    f = _jit.njit(cache=False)(_kernel)
    g = _jit.njit(_kernel)
    x = np.linspace(0.0, 3.0, 7)
    assert f.py_func is _kernel and g.py_func is _kernel
    assert math.isclose(f(x), _kernel(x), rel_tol=1e-15)


def test_without_numba_njit_is_the_identity(monkeypatch):
    monkeypatch.setattr(_jit, "_numba_njit", None)
    assert _jit.njit(_kernel) is _kernel                     # @njit
    assert _jit.njit(cache=True, nogil=True)(_kernel) is _kernel   # @njit(...)


CODE = """
import json, numpy as np
from graspviz import preshape
from graspviz.quality import epsilon, force_closure
rng = np.random.default_rng(1)
p = rng.normal(size=(6, 3, 3)); p /= np.linalg.norm(p, axis=-1, keepdims=True)
n = p + 0.25 * rng.normal(size=p.shape); n /= np.linalg.norm(n, axis=-1, keepdims=True)
f = [preshape.objective(x, a, 0.0255) for x, a in ((0.05, 0.1), (0.07, -0.3), (0.09, 0.4))]
print(json.dumps({"f": f, "fc": force_closure(p, n, 0.6).tolist(),
                  "eps": epsilon(p, n, 0.6, n_starts=4).tolist()}))
"""


def test_the_same_source_gives_the_same_numbers_run_as_plain_python():
    # NUMBA_DISABLE_JIT=1: every njit kernel runs as the Python it is written in
    import contextlib
    import io
    import json
    import os
    import subprocess
    import sys

    from numba.core import config

    env = dict(os.environ, NUMBA_DISABLE_JIT="1")  # read at import: a fresh process
    out = subprocess.run([sys.executable, "-c", CODE], env=env, capture_output=True,
                         text=True, check=True, timeout=120)
    plain = json.loads(out.stdout)
    assert not config.DISABLE_JIT    # this process compiles: the compiled numbers here
    here = io.StringIO()
    with contextlib.redirect_stdout(here):
        exec(CODE, {})
    compiled = json.loads(here.getvalue())
    assert plain["fc"] == compiled["fc"] and 0 < sum(plain["fc"]) < 6
    np.testing.assert_allclose(plain["f"], compiled["f"], rtol=1e-13)
    np.testing.assert_allclose(plain["eps"], compiled["eps"], rtol=1e-10, atol=0.0)
