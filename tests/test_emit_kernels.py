"""derivation.emit.shared_kernels: a run of stage entries used by two functions becomes one
kernel, except a run of constants (a variant's zero flap rates), which each function writes
inline. Emitted, compiled and compared with the expressions evaluated by hand."""

import numpy as np
import sympy as sp

from derivation.emit import Function, Out, shared_kernels
from tests.test_emit_loops import _compiled, _scalar

x, y, z, c, k = sp.symbols("x y z c k", real=True)


def _function(name, scale):
    stages = (((c, sp.Integer(0)),), ((k, x * y + sp.sin(x)),))
    out = Out("out", sp.Matrix([scale * k + c + z]), "a sum")
    args = tuple(_scalar(str(s)) for s in (x, y, z))
    return Function(name, "Shares stages.", "test", args, (out,), stages)


def test_a_shared_run_is_a_kernel_and_a_run_of_constants_is_inline(tmp_path):
    one, two = _function("one", 2), _function("two", 3)
    kernels = shared_kernels([one, two])
    assert [kernel.run for kernel in kernels.values()] == [((k, x * y + sp.sin(x)),)]
    module, text = _compiled(tmp_path, [one, two])
    assert text.count("def _stage_") == 1 and text.count("c = 0") == 2
    for function, scale in ((module.one, 2), (module.two, 3)):
        got = np.full(1, np.nan)
        function(0.5, 1.5, 0.25, got)
        assert abs(got[0] - (scale * (0.75 + np.sin(0.5)) + 0.25)) < 1e-15
