"""A Simulation stepped from Python: its views of the particles are read-only, show the
state they were taken at, and outlive the simulation's name."""

import gc

import numpy as np
import pytest

import sphfsi
from conftest import CASES


@pytest.fixture()
def sim():
    case = sphfsi.Case.load(CASES / "dam_break_floating_box.toml", set={"time.end": 0.05})
    return sphfsi.Simulation(case, threads=2)


def test_views_are_read_only(sim):
    fluid = sim.fluid
    for name in fluid.keys():
        a = fluid[name]
        assert not a.flags.writeable, name
        with pytest.raises(ValueError):
            a.setflags(write=True)
    with pytest.raises(ValueError):
        fluid.positions[0, 0] = 1.0
    assert fluid.positions.shape == (len(fluid), 2)
    assert sim.boundary.positions.shape == (len(sim.boundary), 2)


def test_a_view_shows_the_state_it_was_taken_at_and_a_new_one_the_new_state(sim):
    before = sim.fluid
    kept = {k: before[k].copy() for k in before.keys()}
    sim.step()
    sim.advance(to=sim.time + 0.002)
    for k, v in kept.items():
        assert np.array_equal(before[k], v), k
    after = sim.fluid
    assert not np.array_equal(after.positions, kept["positions"])
    # The same particles, numbered by their ids, in the solver's current order.
    assert sorted(after.ids) == sorted(kept["ids"])


def test_views_stay_valid_after_the_simulation_is_dropped():
    case = sphfsi.Case.load(CASES / "dam_break_floating_box.toml", set={"time.end": 0.05})
    s = sphfsi.Simulation(case)
    s.step()
    p, rho = s.fluid.positions, s.fluid.density
    want = p.copy(), rho.copy()
    del s
    gc.collect()
    [np.ones(10**6) for _ in range(5)]  # reuse freed memory, if any were freed
    assert np.array_equal(p, want[0]) and np.array_equal(rho, want[1])


def test_advance_lands_on_the_time_asked_and_bodies_report_their_state(sim):
    sim.advance(to=0.01)
    assert sim.time == pytest.approx(0.01, abs=1e-12)
    box = sim.bodies["box"]
    assert box.mass == pytest.approx(80.0)
    assert len(box.position) == 2 and box.applied_force == (0.0, 0.0, 0.0)
    with pytest.raises(KeyError):
        sim.bodies["nobody"]


def test_a_lent_simulation_cannot_be_stepped_nor_used_after_its_callback(tmp_path):
    case = sphfsi.Case.load(CASES / "dam_break_floating_box.toml", set={"time.end": 0.002})
    kept = []

    def look(s):
        kept.append(s)
        assert not s.fluid.positions.flags.writeable
        with pytest.raises(RuntimeError):
            s.step()

    sphfsi.run(case, out=tmp_path / "r", progress=False, on_step=look)
    with pytest.raises(RuntimeError):
        kept[0].time


def test_an_exception_in_a_callback_stops_the_run_with_a_checkpoint(tmp_path):
    case = sphfsi.Case.load(CASES / "dam_break_floating_box.toml", set={"time.end": 0.05})

    def fail(s):
        if s.steps == 10:
            raise ValueError("enough")

    with pytest.raises(ValueError, match="enough"):
        sphfsi.run(case, out=tmp_path / "r", progress=False, on_step=fail)
    summary = sphfsi.open(tmp_path / "r").summary
    assert summary["status"] == "stopped" and summary["steps"] == 10
    assert summary["checkpoint"]


def test_the_gil_is_released_while_a_run_steps(tmp_path):
    import threading

    case = sphfsi.Case.load(CASES / "dam_break_floating_box.toml", set={"time.end": 0.3})
    done = threading.Event()

    def go():
        sphfsi.run(case, out=tmp_path / "r", progress=False)
        done.set()

    worker = threading.Thread(target=go)
    worker.start()
    count = 0
    while not done.is_set():
        count += 1  # pure Python: runs only while the run's thread does not hold the GIL
    worker.join()
    # Held for the run's second or more, the GIL would let this loop run only between
    # the run's own returns to Python: a few switch intervals, no more.
    assert count > 100_000, count
