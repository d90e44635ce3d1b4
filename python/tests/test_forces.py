"""Loads from Python: a spring and a damper written in Python act on rapier's bodies as
the mechanics says."""

import math

import numpy as np

import sphfsi
from conftest import CASES

# A box well clear of a shallow layer of water: only gravity and the Python spring act.
CLEAR = """
name = "spring_box"
gravity = [0.0, -9.81]

[fluid]
density = 1000.0
sound_speed_factor = 10.0
viscosity = 1.0e-3
eos = "tait"

[[fluid.blocks]]
min = [0.0, 0.0]
max = [1.0, 0.2]

[walls.tank]
shape = "polyline"
points = [[0.0, 1.0], [0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]
fluid_side = "left"

[boundary]
model = "adami"

[bodies.box]
shape = { type = "box", half_extents = [0.05, 0.05] }
position = [0.5, 0.7]
density = 500.0

[discretization]
dx = 0.02
kernel = "wendland_c2"

[time]
end = 2.0
output_interval = 0.5
"""


def upward_crossings(t, y):
    """Times where y crosses its mean upward (linear interpolation)."""
    z = y - y.mean()
    k = np.nonzero((z[:-1] < 0) & (z[1:] >= 0))[0]
    return t[k] - z[k] * (t[k + 1] - t[k]) / (z[k + 1] - z[k])


def test_a_spring_in_python_makes_the_body_oscillate_at_its_period(tmp_path):
    case = sphfsi.Case.from_toml(CLEAR)
    period = 0.4  # s, chosen: five periods in the run, amplitude g/ω² = 4 cm
    mass = 500.0 * 0.1 * 0.1  # kg/m: the box's density times its area
    k = mass * (2 * math.pi / period) ** 2
    y0 = 0.7
    track = []

    def spring(sim):
        box = sim.bodies["box"]
        x, y = box.position
        assert abs(box.mass - mass) < 1e-9 * mass
        box.apply_force(0.0, -k * (y - y0))
        track.append((sim.time, y))

    sphfsi.run(case, out=tmp_path / "spring", progress=False, on_step=spring)
    t, y = np.array(track).T
    assert y.min() - 0.05 > 0.2 + 0.1, "the box stays clear of the water (2h and more)"
    crossings = upward_crossings(t, y)
    assert len(crossings) >= 4
    measured = np.diff(crossings).mean()
    assert abs(measured / period - 1) < 0.005, f"period {measured:.5f} s, expected {period} s"
    # The centre of the oscillation: where the spring holds the weight.
    assert abs(y.mean() - (y0 - mass * 9.81 / k)) < 0.02 * mass * 9.81 / k


def heave(tmp_path, name, damping):
    """The box of floating_box_still_water (released 5 cm above its draft), with a
    Python damper F = -c v on its heave, at twice the case's spacing."""
    case = sphfsi.Case.load(
        CASES / "floating_box_still_water.toml",
        set={"discretization.dx": 0.04, "time.end": 1.6, "time.output_interval": 0.4},
    )
    track = []

    def damper(sim):
        box = sim.bodies["box"]
        box.apply_force(0.0, -damping * box.velocity[1])
        track.append((sim.time, box.position[1]))

    sphfsi.run(case, out=tmp_path / name, progress=False, on_step=damper)
    return np.array(track).T


def test_a_damper_in_python_takes_energy_out_of_a_floating_box_heave(tmp_path):
    c = 400.0  # N·s/m per metre of depth
    mass = 500.0 * 0.4 * 0.4
    t0, y0 = heave(tmp_path, "free", 0.0)
    t1, y1 = heave(tmp_path, "damped", c)
    # The heave's swing (peak to peak) over its second half period and on, 0.5-1.6 s.
    window = lambda t: (t >= 0.5) & (t <= 1.6)  # noqa: E731
    free = np.ptp(y0[window(t0)])
    damped = np.ptp(y1[window(t1)])
    ratio = damped / free
    print(f"heave swing over 0.5-1.6 s: free {free:.4f} m, damped {damped:.4f} m, ratio {ratio:.3f}")
    # A damper only takes energy out; it cannot take it out faster than it would from the
    # bare mass (the added mass only slows the decay): exp(-c t / 2m) at the window's start.
    assert ratio < 1.0
    assert ratio > math.exp(-c * 1.6 / (2 * mass))
