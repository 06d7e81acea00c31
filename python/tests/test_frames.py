"""Frames and films from Python are droplab record's bytes."""
import os

import droplab
import matplotlib.image
import numpy
import pytest
from conftest import WETTING, command_line, read

# Three frames: at 0, 5 and 10 us.
SET = {"time.end": 1e-5}
SMALL = (320, 180)


def test_a_png_film_and_its_frames_are_droplab_records(tmp_path):
    code, _, err = command_line("record", WETTING, "--set", "time.end=1e-5", "--threads", "1",
                                "--size", "320x180", "--style", "smooth", "--png",
                                str(tmp_path / "cli"))
    assert code == 0, err
    names = sorted(os.listdir(tmp_path / "cli"))
    assert len(names) == 3

    case = droplab.load_case(WETTING, set=SET)
    first = droplab.Simulation(case, threads=1).frame(style="smooth", size=SMALL)
    png = matplotlib.image.imread(tmp_path / "cli" / names[0])
    assert numpy.array_equal(first.pixels, numpy.round(png[..., :3] * 255).astype(numpy.uint8))
    assert first.png()[:8] == b"\x89PNG\r\n\x1a\n" and first._repr_png_() == first.png()

    sim = droplab.Simulation(case, threads=1)
    assert sim.record(tmp_path / "py", style="smooth", size=SMALL) == 3
    assert sorted(os.listdir(tmp_path / "py")) == names
    for name in names:
        assert read(tmp_path / "py" / name) == read(tmp_path / "cli" / name)
    assert sim.time == 1e-5


def test_an_mp4_film_is_droplab_records(tmp_path):
    code, _, err = command_line("record", WETTING, "--set", "time.end=1e-5", "--threads", "1",
                                "--size", "320x180", "--mp4", str(tmp_path / "cli.mp4"))
    assert code == 0, err
    sim = droplab.Simulation(droplab.load_case(WETTING, set=SET), threads=1)
    assert sim.record(tmp_path / "py.mp4", size=SMALL) == 3
    assert read(tmp_path / "py.mp4") == read(tmp_path / "cli.mp4")


def test_words_it_does_not_know_are_refused_before_anything_is_written(tmp_path):
    sim = droplab.Simulation(droplab.load_case(WETTING, set=SET), threads=1)
    with pytest.raises(droplab.CaseError, match="mode.*rainbow.*phase, normal"):
        sim.frame(mode="rainbow")
    with pytest.raises(droplab.CaseError, match="overlay.*glitter"):
        sim.record(tmp_path / "x.mp4", overlay=["interface", "glitter"])
    with pytest.raises(droplab.CaseError, match="even width"):
        sim.record(tmp_path / "x.mp4", size=(321, 180))
    with pytest.raises(droplab.CaseError, match="zoom"):
        sim.frame(zoom=(0, 0, 1, 1))
    assert not os.path.exists(tmp_path / "x.mp4")
    assert sim.steps == 0
