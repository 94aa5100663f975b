"""sphtank: a 2-D weakly-compressible SPH numerical wave flume.

    import sphtank as st
    scene = st.Scene(dx=0.02, depth=0.45)
    scene.tank(length=6.0, height=0.7)
    scene.piston(wave=st.RegularWave(height=0.05, period=1.2))
    scene.fill()
    scene.gauge(2.0)
    result = st.run(scene, "out/my_flume", t_end=8.0)
    print(st.analysis.zero_crossing(result.t, result.column("eta_x2.00"), t0=5.0))
"""
import os as _os

# OpenMP threads that wait at a barrier spin for 300 000 rounds by default
# (libgomp): with another process on the cores, two 2-thread runs side by
# side then took 19x the time of one, and a 2-thread run beside one busy core
# was slower than on one thread. 1000 rounds give about the fair share when
# shared and keep small scenes' second thread awake between a step's sweeps,
# which 300 did not (docs/performance.md). Set before libgomp loads.
_os.environ.setdefault("GOMP_SPINCOUNT", "1000")

from . import analysis, waves  # noqa: F401,E402
from ._lib import (SphError, SphInvalidError, SphIOError, SphMemoryError,  # noqa: F401
                   SphNoFluidError, SphStateError, SphTimeStepError, SphUnstableError,
                   version)
from .runner import MachWarning, RunInterrupted, RunResult, Runner  # noqa: F401
from .scene import Scene  # noqa: F401
from .sim import Simulation, set_threads  # noqa: F401
from .sweep import sweep  # noqa: F401
from .signals import (FocusedWave, IrregularWave, PaddleSeries, SolitaryWave,  # noqa: F401
                      SurfaceSeries)
from .wavemaker import RegularWave, SteepWaveWarning  # noqa: F401

__version__ = version()  # libsph's, from the file VERSION


def run(scene: Scene, out: str, t_end: float, **options) -> RunResult:
    """Builds a scene and runs it.

    Parameters
    ----------
    scene : Scene
        The scene.
    out : str
        The output folder.
    t_end : float
        Simulated time [s].
    **options
        Those of :class:`Runner` (output_every, gauge_every, threads,
        progress, ...).

    Returns
    -------
    RunResult
        The gauges and summary; run.json is written into out.
    """
    return Runner(scene.build(), out, t_end, **options).run()
