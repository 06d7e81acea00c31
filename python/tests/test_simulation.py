"""Simulations from Python run to the same bytes as the command line, restart bit for bit,
change live keys, stop at Ctrl-C and stay usable, and leak nothing."""
import os
import resource
import signal
import threading

import droplab
import numpy
import pytest
from conftest import SHORT, WETTING, command_line, read


@pytest.mark.parametrize("threads", [1, 2])
def test_a_simulation_run_to_the_end_is_droplab_runs_bytes(tmp_path, short_case, threads):
    code, _, err = command_line("run", WETTING, "--set", "time.end=2e-5", "--threads",
                                str(threads), "--quiet", "--out", str(tmp_path / "cli"))
    assert code == 0, err
    sim = droplab.Simulation(short_case, threads=threads)
    sim.run()
    sim.save_state(tmp_path / "state.csv")
    assert read(tmp_path / "state.csv") == read(tmp_path / "cli" / "state.csv")
    assert sim.time == 2e-5

    result = droplab.run(short_case, out=tmp_path / "py", threads=threads)
    assert result.status == "done"
    for name in ("state.csv", "series.csv"):
        assert read(tmp_path / "py" / name) == read(tmp_path / "cli" / name)
    assert set(result.series) >= {"t", "contact_length", "angle_left"}
    assert numpy.all(numpy.diff(result.series["t"]) > 0)
    assert result.summary["steps"] == sim.steps
    # summary.json writes twelve digits
    assert result.summary["reference"]["contact_length"] == pytest.approx(
        sim.reference()["contact_length"], rel=1e-11)


def test_run_without_a_folder_keeps_the_series_and_leaves_no_files(short_case):
    result = droplab.run(short_case)
    assert result.out is None
    assert result.series["t"][-1] == pytest.approx(2e-5, rel=1e-12)


def test_a_restart_continues_bit_for_bit(tmp_path, short_case):
    whole = droplab.Simulation(short_case, threads=2)
    whole.run()
    whole.save_state(tmp_path / "whole.csv")

    first = droplab.Simulation(short_case, threads=1)
    first.run(until=1e-5)  # an output time: the step sequence is the whole run's
    first.save_state(tmp_path / "half.csv")
    second = droplab.Simulation(short_case, threads=2, restart=tmp_path / "half.csv")
    assert second.time == 1e-5 and second.steps == first.steps
    second.run()
    second.save_state(tmp_path / "second.csv")
    assert read(tmp_path / "second.csv") == read(tmp_path / "whole.csv")


def test_live_keys_change_between_steps_and_others_are_refused(short_case):
    sim = droplab.Simulation(short_case, threads=1)
    sim.step()
    sim.set("surface.contact_angle", 90)
    assert sim.get("surface.contact_angle") == 90.0
    assert short_case.get("surface.contact_angle") == 60.0  # the case as loaded stays
    with pytest.raises(droplab.CaseError, match="particles.dx: cannot change while the case runs"):
        sim.set("particles.dx", 1e-6)
    with pytest.raises(droplab.CaseError, match=r"surface\.contact_angle: expected .*\(0, 180\)"):
        sim.set("surface.contact_angle", 0)
    with pytest.raises(droplab.CaseError, match="no such key"):
        sim.set("surface.angle", 30)
    sim.step()
    assert sim.steps == 2


def test_particles_are_copies_of_that_moment(short_case):
    sim = droplab.Simulation(short_case, threads=1)
    p = sim.particles()
    x = p["x"].copy()
    sim.run(until=5e-6)
    assert numpy.array_equal(p["x"], x)
    q = sim.particles()
    fluid = ~q["wall"]
    assert not numpy.array_equal(q["x"][fluid], x[fluid])
    assert q["normal"].shape == (sim.particle_count, 2)
    assert set(q["phase"][fluid]) == {0, 1} and set(q["phase"][~fluid]) == {-1}
    assert numpy.all(numpy.isnan(q["rho"][~fluid])) and numpy.all(q["rho"][fluid] > 700)
    assert q["phase_names"] == ["water", "oil"]


def test_diagnostics_carry_their_units(short_case):
    sim = droplab.Simulation(short_case, threads=1)
    sim.run(until=5e-6)
    d = sim.diagnostics()
    assert d.units["contact_length"] == "m" and d.units["angle_left"] == "deg"
    assert d.units["max_density_error"] == ""
    assert 0 < d["contact_length"] < 1e-3


def test_ctrl_c_stops_a_run_between_steps_and_it_goes_on(tmp_path):
    case = droplab.load_case(WETTING, set={"time.end": 1.0})
    sim = droplab.Simulation(case, threads=1)

    def interrupt_once_it_steps():
        while sim.steps == 0:
            threading.Event().wait(0.001)
        os.kill(os.getpid(), signal.SIGINT)

    t = threading.Thread(target=interrupt_once_it_steps)
    t.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    t.join()
    assert 0 < sim.time < 1.0
    steps = sim.steps
    sim.step()
    assert sim.steps == steps + 1


def test_a_thousand_simulations_made_and_dropped_keep_the_memory(short_case):
    small = droplab.load_case(WETTING, set={"particles.dx": 1e-5})

    def resident_kb():
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * resource.getpagesize() // 1024

    for _ in range(20):  # the allocator's pools, NumPy's import and the module's first use
        droplab.Simulation(small, threads=1).particles()
    before = resident_kb()
    for _ in range(1000):
        sim = droplab.Simulation(small, threads=1)
        sim.particles()
        del sim
    assert resident_kb() - before < 10 * 1024


def test_a_blow_up_raises_with_the_time_and_step():
    case = droplab.load_case(WETTING, set={"time.end": 1e-4, "surface.sigma": 50.0})
    sim = droplab.Simulation(case, threads=1)
    with pytest.raises(droplab.SimulationError, match=r"blew up.*t = .*step"):
        sim.run()
    with pytest.raises(droplab.SimulationError):
        sim.step()
