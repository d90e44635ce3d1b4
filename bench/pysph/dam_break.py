"""PySPH peer benchmark: the project's 2D dam break with PySPH's WCSPH scheme.

Modelled on PySPH's own example ``pysph.examples.dam_break_2d`` (same scheme
options: WCSPHScheme, Tait EOS with gamma = 7, artificial viscosity alpha = 0.1,
Hughes-Graham wall correction, Ferrari h update, XSPH, PEC integrator,
WendlandQuintic kernel, adaptive time step), with the project's geometry:

* a 1 m x 2 m water column against the left wall of a 4 m wide, 4 m high tank,
  walls at x = 0, x = 4 and y = 0 (the wall faces; fluid particles start at
  (i + 1/2) dx, so dx = 0.01 gives 100 x 200 = 20 000 fluid particles and
  dx = 1/29 gives 29 x 58 = 1682);
* rho0 = 1000, g = 9.81, c0 = 10 sqrt(2 g 2) = 62.6 m/s, h = 1.3 dx.

It runs a fixed number of steps (``--steps``, default 500) and prints the
number of fluid particles, the steps taken, the wall time of the stepping
(``solver.solve()`` only: code generation and compilation happen earlier, in
``setup()``, and are cached under ``$HOME/.pysph`` after the first run) and
fluid particle-steps per second.

Run, e.g.::

    OMP_NUM_THREADS=2 python dam_break.py --openmp --dx 0.01 --steps 500

Any PySPH Application option works too (``--kernel CubicSpline``, ``--cfl``,
``--tf``, ``--timestep``/``--no-adaptive-timestep``, ``-d DIR``, ...).
File output is off unless ``--output`` is given.
"""

import os
import time

import numpy as np

from pysph.base.kernels import WendlandQuintic
from pysph.base.utils import get_particle_array
from pysph.solver.application import Application
from pysph.sph.integrator import PECIntegrator
from pysph.sph.scheme import WCSPHScheme

COLUMN_W, COLUMN_H = 1.0, 2.0
TANK_W, TANK_H = 4.0, 4.0
G = 9.81
RHO0 = 1000.0
GAMMA = 7.0
C0 = 10.0 * np.sqrt(2.0 * G * COLUMN_H)  # 62.64 m/s
ALPHA = 0.1
BETA = 0.0
HDX = 1.3
NLAYERS = 4  # wall particle layers, as in PySPH's example (non-staggered)


class DamBreakBench(Application):

    def add_user_options(self, group):
        group.add_argument('--dx', type=float, default=0.01,
                           help='Particle spacing (m).')
        group.add_argument('--hdx', type=float, default=HDX,
                           help='h = hdx * dx.')
        group.add_argument('--steps', type=int, default=500,
                           help='Number of time steps (ignored if '
                                '--max-steps is given).')
        group.add_argument('--output', action='store_true', default=False,
                           help='Write PySPH output files (off by default).')

    def consume_user_options(self):
        o = self.options
        self.dx = o.dx
        self.hdx = o.hdx
        self.h = self.hdx * self.dx
        if o.max_steps == 1 << 31:  # --max-steps not given
            o.max_steps = o.steps
        if not o.output:
            o.disable_output = True

    def create_scheme(self):
        return WCSPHScheme(
            ['fluid'], ['boundary'], dim=2, rho0=RHO0, c0=C0,
            h0=HDX * 0.01, hdx=HDX, gy=-G, alpha=ALPHA, beta=BETA,
            gamma=GAMMA, hg_correction=True, update_h=True
        )

    def configure_scheme(self):
        self.scheme.configure(h0=self.h, hdx=self.hdx)
        self.scheme.configure_solver(
            kernel=WendlandQuintic(dim=2), integrator_cls=PECIntegrator,
            tf=1000.0,  # the step count ends the run; --tf overrides
            dt=0.125 * self.h / C0, adaptive_timestep=True, n_damp=50,
            fixed_h=False, pfreq=10**9,
        )

    def create_particles(self):
        dx = self.dx
        nx = int(round(COLUMN_W / dx))
        ny = int(round(COLUMN_H / dx))
        xf, yf = np.mgrid[0:nx, 0:ny].astype(float)
        xf = ((xf + 0.5) * dx).ravel()
        yf = ((yf + 0.5) * dx).ravel()

        # Wall particles on the same lattice, NLAYERS layers outside the
        # faces x = 0, x = TANK_W, y = 0; side walls up to y = TANK_H.
        ntx = int(round(TANK_W / dx)) + 2 * NLAYERS
        nty = int(round(TANK_H / dx)) + NLAYERS
        xt, yt = np.mgrid[0:ntx, 0:nty].astype(float)
        xt = ((xt + 0.5) * dx - NLAYERS * dx).ravel()
        yt = ((yt + 0.5) * dx - NLAYERS * dx).ravel()
        wall = (xt < 0.0) | (xt > TANK_W) | (yt < 0.0)
        xt, yt = xt[wall], yt[wall]

        m = RHO0 * dx * dx
        fluid = get_particle_array(name='fluid', x=xf, y=yf, h=self.h, m=m,
                                   rho=RHO0)
        boundary = get_particle_array(name='boundary', x=xt, y=yt, h=self.h,
                                      m=m, rho=RHO0)
        self.scheme.setup_properties([fluid, boundary])
        return [fluid, boundary]

    def post_step(self, solver):
        self._dts.append(solver.dt)
        if solver.count == 1:
            self._t_after_first = time.perf_counter()

    def solve(self):
        self._dts = []
        self._t_after_first = None
        t0 = time.perf_counter()
        self.solver.solve(not self.options.quiet)
        t1 = time.perf_counter()
        self._report(t1 - t0, t1)

    def _report(self, wall, t_end):
        from compyle.config import get_config
        s = self.solver
        fluid = [pa for pa in self.particles if pa.name == 'fluid'][0]
        bnd = [pa for pa in self.particles if pa.name == 'boundary'][0]
        n = fluid.get_number_of_particles()
        steps = s.count
        dts = np.asarray(self._dts)
        print()
        print('PySPH dam break benchmark')
        print('  openmp            : %s (OMP_NUM_THREADS=%s)' % (
            get_config().use_openmp, os.environ.get('OMP_NUM_THREADS')))
        print('  kernel            : %s' % type(s.kernel).__name__)
        print('  dx, h0            : %.6g m, %.6g m' % (self.dx, self.h))
        print('  c0                : %.4f m/s' % C0)
        print('  fluid particles   : %d' % n)
        print('  wall particles    : %d' % bnd.get_number_of_particles())
        print('  steps             : %d' % steps)
        print('  simulated time    : %.6g s' % s.t)
        if len(dts):
            print('  dt first/last/mean: %.4g / %.4g / %.4g s (cfl %.3g)' % (
                dts[0], dts[-1], s.t / steps, s.cfl))
        u, v, rho = fluid.get('u', 'v', 'rho')
        print('  end: max |v| %.4g m/s, rho %.2f..%.2f, front x %.4f m' % (
            np.sqrt(u * u + v * v).max(), rho.min(), rho.max(),
            fluid.get('x').max()))
        print('  stepping wall time: %.4f s' % wall)
        print('  particle-steps/s  : %.4g' % (n * steps / wall))
        if self._t_after_first is not None and steps > 1:
            w2 = t_end - self._t_after_first
            print('  excl. first step  : %.4f s, %.4g particle-steps/s' % (
                w2, n * (steps - 1) / w2))


if __name__ == '__main__':
    app = DamBreakBench(fname='dam_break',
                        output_dir='/tmp/pysph_dam_break_output')
    app.run()
