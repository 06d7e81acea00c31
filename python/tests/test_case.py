"""Cases from Python: load_case reads and checks them as the command line does, and errors are
CaseError naming the file, line and key."""
import droplab
import pytest
from conftest import WETTING


def test_overrides_are_the_command_lines(short_case):
    c = droplab.load_case(WETTING, set={"surface.contact_angle": 120, "time.end": 2e-5,
                                        "surface.contact_model": "force",
                                        "output.vtk": False})
    assert c.name == "wetting"
    assert c.get("surface.contact_angle") == 120.0
    assert c.get("surface.contact_model") == "force"
    assert c.get("output.vtk") is False
    assert c.end_time == 2e-5
    assert c.overrides == ["surface.contact_angle=120", "time.end=2e-05",
                           'surface.contact_model="force"', "output.vtk=false"]


def test_an_element_of_an_array_of_tables_by_its_index():
    c = droplab.load_case(WETTING)
    r = c.get("fill.1.radius")
    c2 = droplab.load_case(WETTING, set={"fill.1.radius": r * 0.5})
    assert c2.get("fill.1.radius") == r * 0.5


def test_a_value_out_of_range_names_the_key_and_what_it_accepts():
    with pytest.raises(droplab.CaseError, match=r"surface\.contact_angle.*\(0, 180\)"):
        droplab.load_case(WETTING, set={"surface.contact_angle": 200})


def test_an_unknown_key_is_refused():
    with pytest.raises(droplab.CaseError, match="surface.contact_angel"):
        droplab.load_case(WETTING, set={"surface.contact_angel": 60})


def test_a_bad_file_names_its_line(tmp_path):
    lines = open(WETTING).read().splitlines()
    line = next(k for k, text in enumerate(lines, 1) if text.startswith("sigma ="))
    lines[line - 1] = "sigma = -1"
    path = tmp_path / "bad.toml"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(droplab.CaseError, match=rf"bad\.toml:{line}.*surface\.sigma"):
        droplab.load_case(path)


def test_a_missing_file_and_a_bad_value_type():
    with pytest.raises(droplab.CaseError, match="no_such_case.toml"):
        droplab.load_case("no_such_case.toml")
    with pytest.raises(droplab.CaseError, match="surface.sigma"):
        droplab.load_case(WETTING, set={"surface.sigma": {"a": 1}})
    assert issubclass(droplab.CaseError, ValueError)


def test_keys_list_the_table_and_say_which_are_live():
    by_path = {k["path"]: k for k in droplab.keys()}
    assert by_path["surface.contact_angle"]["live"]
    assert by_path["surface.contact_angle"]["unit"] == "deg"
    assert not by_path["particles.dx"]["live"]
    assert "force" in by_path["surface.contact_model"]["choices"]
