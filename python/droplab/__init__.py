"""DropLab from Python: load a case, run it or step it, read its particles and diagnostics.

The same engine and case reader as the command line ``droplab`` (README "Python"): a case runs
to the same bytes here as with ``droplab run`` for the same case and threads.

    import droplab
    case = droplab.load_case("cases/wetting.toml", set={"surface.contact_angle": 120,
                                                        "time.end": 2e-4})
    sim = droplab.Simulation(case, threads=2)
    sim.run(until=1e-4)                 # Ctrl-C stops it between steps; sim stays usable
    sim.set("surface.contact_angle", 90)  # the keys the live sliders change
    sim.run()                           # on to time.end
    print(sim.diagnostics()["contact_length"], sim.reference()["contact_length"])

    result = droplab.run(case, out="out/study/120")   # series.csv, summary.json, state.csv
    result.series["contact_length"], result.summary["equilibrium"]

Units are SI throughout (angles in degrees, as in the case files). Bad input raises
``CaseError`` (a ValueError) naming the file, line and key, as the command line does; a run that
blows up raises ``SimulationError`` with the time and step.
"""

import csv
import json
import math
import numbers
import os
import tempfile

from . import _droplab
from ._droplab import Case, CaseError, SimulationError

__all__ = ["Case", "CaseError", "Diagnostics", "Frame", "RunResult", "Simulation",
           "SimulationError", "keys", "load_case", "reference", "run"]


def _toml(value, key):
    """A Python value as the command line's --set writes it (TOML)."""
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        return repr(v) if math.isfinite(v) else ("nan" if v != v else ("inf" if v > 0 else "-inf"))
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml(v, key) for v in value) + "]"
    raise CaseError(f"set: {key}: expected a number, a boolean, a string or a list of them, "
                    f"got {type(value).__name__}")


def keys():
    """Every key a case file may hold, as droplab keys prints them (cases/README.md).

    A list of dicts with path, type, unit, default, accepts, choices, meaning, and live (whether
    Simulation.set can change it between steps)."""
    return _droplab._keys()


def load_case(path, set=None):
    """Reads a case file (cases/*.toml) into a Case, with every check of the command line.

    set: a dict of overrides by dotted key path, as --set takes them: {"surface.contact_angle":
    120, "fill.1.radius": 5e-5, "time.end": 1e-3}; values are numbers, booleans, strings or lists.
    Raises CaseError naming the file, line and key for a bad file or value."""
    overrides = []
    for key, value in (set or {}).items():
        if not isinstance(key, str):
            raise CaseError(f"set: keys are dotted paths such as 'surface.sigma', got {key!r}")
        overrides.append(f"{key}={_toml(value, key)}")
    return _droplab._load_case(os.fspath(path), overrides)


class Diagnostics(dict):
    """The case's diagnostics at one moment, by name (README "Output files"), in SI units.

    A dict of floats (NaN where the quantity cannot be measured), with .units giving each one's
    unit ("m", "deg", "Pa", "" for ratios)."""

    def __init__(self, values, units):
        super().__init__(values)
        self.units = dict(units)


def _overlays(overlay):
    return overlay if isinstance(overlay, str) else ",".join(overlay)


def _size(size):
    width, height = size
    return int(width), int(height)


def _zoom(zoom):
    return None if zoom is None else [float(v) for v in zoom]


class Frame:
    """A picture of a simulation, as droplab record draws it: .pixels is an H x W x 3 uint8
    NumPy array (rows top to bottom), .time the simulated time (s). A notebook shows it inline;
    save(path) writes it as a PNG; numpy.asarray(frame) is the array."""

    def __init__(self, pixels, time):
        self.pixels = pixels
        self.time = time

    @property
    def shape(self):
        return self.pixels.shape

    def __array__(self, dtype=None):
        return self.pixels if dtype is None else self.pixels.astype(dtype)

    def __getitem__(self, index):
        return self.pixels[index]

    def png(self):
        """The PNG file's bytes."""
        return _droplab._png(self.pixels)

    def _repr_png_(self):
        return self.png()

    def save(self, path):
        """Writes the frame as a PNG file (its folder made if missing)."""
        folder = os.path.dirname(os.fspath(path))
        if folder:
            os.makedirs(folder, exist_ok=True)
        with open(os.fspath(path), "wb") as f:
            f.write(self.png())

    def __repr__(self):
        h, w, _ = self.pixels.shape
        return f"<droplab.Frame {w}x{h} at t = {self.time:.6g} s>"


class Simulation:
    """A case stepped from Python.

    Simulation(case, threads=0, restart=None): threads as --threads (0: all cores; the results
    are the same bytes on any number); restart a state.csv to continue from bit for bit, as
    --restart does. The simulation stops at the case's output times as droplab run does, so a run
    to time.end ends in the same state."""

    def __init__(self, case, threads=0, restart=None):
        if not isinstance(case, Case):
            raise TypeError("Simulation: expected a Case from droplab.load_case")
        self._case = case
        self._sim = _droplab._Simulation(case, int(threads),
                                         "" if restart is None else os.fspath(restart))

    @property
    def case(self):
        """The Case this simulation was made from (as loaded: live changes are in get())."""
        return self._case

    @property
    def time(self):
        """Simulated time, s."""
        return self._sim.time

    @property
    def steps(self):
        """Steps taken since time 0 (a restart continues the count)."""
        return self._sim.steps

    @property
    def end_time(self):
        """time.end of the case, s."""
        return self._sim.end_time

    @property
    def particle_count(self):
        """Particles, fluid and wall."""
        return self._sim.size

    def step(self):
        """One time step (landing on the next output time or time.end where it would pass
        them). Raises SimulationError if the step blows up; the simulation is then unusable."""
        self._sim.step()

    def run(self, until=None):
        """Steps until the simulated time `until` (s; time.end if None), landing on it.

        The GIL is released while it runs. Ctrl-C (KeyboardInterrupt) stops it between steps and
        leaves the simulation usable. Raises SimulationError if the run blows up."""
        self._sim.run(None if until is None else float(until))

    def set(self, key, value):
        """Changes a key between steps, as the live sliders do (keys() says which are live:
        contact angles, windows, line friction, body force, damping...). The rules between keys
        hold: a static angle moved past a window's end takes the end with it. Raises CaseError
        for a key that cannot change while the case runs, or a value out of its range."""
        self._sim.set(key, float(value))

    def get(self, key):
        """The value of a key now (after any set), in its unit."""
        return self._sim.get(key)

    def particles(self):
        """The particles now, as NumPy arrays (copies: they do not change as the simulation goes
        on). Keys: x, y (m), vx, vy (m/s), rho (kg/m^3; NaN for walls), p (Pa), phase (index in
        phase_names; -1 for walls), cbar (smoothed colour), normal (N x 2, the colour gradient,
        1/m), curvature (1/m), wall (bool), and phase_names (a list). Fluid particles first, in
        state.csv's order, then walls."""
        import numpy  # noqa: F401  (the arrays are NumPy's; say so early if it is missing)
        return self._sim.particles()

    def diagnostics(self):
        """The case's diagnostics measured now (a Diagnostics: a dict with .units)."""
        values, units = self._sim.measure()
        return Diagnostics(values, units)

    def reference(self):
        """The analytic answers for this case (summary.json's "reference"): the cap of the
        drop's own area, the meniscus arc, the Laplace jump, the n = 2 mode."""
        return self._sim.reference()

    def frame(self, mode="phase", style="particles", size=(1280, 720),
              overlay=("interface", "caption"), zoom=None):
        """The state now as droplab record draws it: a Frame (its .pixels the same bytes as the
        PNG frame droplab record --png writes for this state, less the alpha channel).

        mode: phase, normal, curvature, pressure, speed, colour, density; style: particles or
        smooth; size: (width, height) in pixels; overlay: a list of interface, normals, forces,
        velocity, caption, particles; zoom: (x0, y0, x1, y1) in m, inside the domain and its
        walls. Raises CaseError for a word it does not know, naming what it accepts."""
        width, height = _size(size)
        pixels = self._sim.frame(mode, style, _overlays(overlay), width, height, _zoom(zoom))
        return Frame(pixels, self.time)

    def record(self, path, until=None, frame_dt=None, mode="phase", style="particles",
               overlay=("interface", "caption"), size=(1280, 720), fps=30, zoom=None):
        """Films the simulation from now until `until` (s; time.end if None) as droplab record
        does: a frame now and at every k * frame_dt (time.output_interval if None) and at
        `until`, written to `path`, an MP4 file (a name ending in .mp4) or a folder of PNG frames
        (frame_000000.png, ...). From time 0 with the same options, the same bytes as droplab
        record. The steps land on the frame times (droplab run's output times only where the two
        agree). Ctrl-C closes the film, playable, and raises KeyboardInterrupt; the simulation
        goes on from there when asked. Returns the number of frames written."""
        width, height = _size(size)
        return self._sim.record(os.fspath(path), None if until is None else float(until),
                                None if frame_dt is None else float(frame_dt), mode, style,
                                _overlays(overlay), width, height, _zoom(zoom), int(fps))

    def save_state(self, path):
        """Writes state.csv at `path`; Simulation(case, restart=path) continues from it bit for
        bit, as droplab run --restart does."""
        self._sim.save_state(os.fspath(path))

    def __repr__(self):
        return (f"<droplab.Simulation {self._sim.name}: t = {self.time:.6g} s of "
                f"{self.end_time:.6g}, {self.steps} steps, {self.particle_count} particles>")


def _read_series(path):
    """series.csv as a dict of NumPy arrays, one per column."""
    import numpy
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    names, body = rows[0], rows[1:]
    return {n: numpy.array([float(r[k]) for r in body]) for k, n in enumerate(names)}


class RunResult:
    """What droplab.run made: out (its folder), status ("done", "interrupted", "blew_up"),
    series (series.csv as a dict of NumPy arrays, one per column, t first), summary
    (summary.json as a dict). to_pandas() gives the series as a pandas DataFrame."""

    def __init__(self, out, series, summary):
        self.out = out
        self.series = series
        self.summary = summary
        self.status = summary.get("status")

    def to_pandas(self):
        """The series as a pandas DataFrame (pandas must be installed)."""
        import pandas
        return pandas.DataFrame(self.series)

    def __repr__(self):
        return f"<droplab.RunResult {self.summary.get('case')}: {self.status}, {self.out}>"


def run(case, out=None, threads=0, restart=None, progress=False, vtk=False):
    """Runs a case to time.end as droplab run does, and returns a RunResult.

    out: the output folder (series.csv, summary.json, state.csv, the same bytes as the command
    line's); None runs in a temporary folder that is removed afterwards (the result keeps the
    series and summary). threads, restart, vtk as the command line's options; progress writes the
    progress line to stderr. Raises CaseError for a refused run, SimulationError if it blows up
    (the files before it stay), KeyboardInterrupt at Ctrl-C (the files are closed and valid)."""
    if not isinstance(case, Case):
        raise TypeError("run: expected a Case from droplab.load_case")
    temp = tempfile.TemporaryDirectory(prefix="droplab_") if out is None else None
    folder = temp.name if temp else os.fspath(out)
    try:
        code, message = _droplab._run_case(case.path, case.overrides, folder, int(threads),
                                           "" if restart is None else os.fspath(restart),
                                           bool(progress), bool(vtk))
        if code == 1:
            raise CaseError(message)
        if code == 130:
            raise KeyboardInterrupt(f"{case.name}: stopped by Ctrl-C")
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
        if code == 3:
            raise SimulationError(f"{case.name}: the run blew up: {message}")
        return RunResult(None if temp else folder, _read_series(os.path.join(folder, "series.csv")),
                         summary)
    finally:
        if temp:
            temp.cleanup()


from . import reference  # noqa: E402  (it uses _droplab, imported above)
