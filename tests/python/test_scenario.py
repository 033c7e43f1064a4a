"""Scenarios from files and from text, validated as the command line validates them."""

import json
import pathlib

import numpy as np
import pytest

import polywall
from conftest import SMALL, cli_message, run_polywall


def test_load_reads_the_file(small_path):
    sc = polywall.load_scenario(small_path)
    assert sc.name == "small-diamond"
    assert sc.robots == 36  # 6 x 6
    assert sc.steps == 200
    assert sc.methods == ["potential", "polygon_wall"]
    assert sc.tracked == [8]
    assert sc.source == small_path
    assert json.loads(sc.text) == json.loads(SMALL.read_text())


def test_parse_names_the_source_in_messages():
    doc = json.loads(SMALL.read_text())
    sc = polywall.parse_scenario(json.dumps(doc), source="<notebook>")
    assert sc.hash == polywall.load_scenario(str(SMALL)).hash  # the same scenario, whatever its origin
    doc["obstacles"][0]["vertices"][2] = [1.0]
    with pytest.raises(polywall.ScenarioError) as e:
        polywall.parse_scenario(json.dumps(doc), source="<notebook>")
    assert str(e.value) == "<notebook>: obstacles[0].vertices[2]: expected a point [x, y]"


def test_invalid_file_raises_the_cli_message(tmp_path, exe):
    doc = json.loads(SMALL.read_text())
    doc["control"]["sigmac"] = doc["control"].pop("sigma_c")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(polywall.ScenarioError) as e:
        polywall.load_scenario(str(bad))
    assert isinstance(e.value, ValueError)
    assert "control.sigmac" in str(e.value) and 'did you mean "sigma_c"' in str(e.value)
    code, _, err = run_polywall(exe, "validate", str(bad))
    assert code == 2
    assert str(e.value) in err  # validate lists the message as load_scenario raises it


def test_missing_file_is_a_scenario_error(tmp_path, exe):
    missing = str(tmp_path / "missing.json")
    with pytest.raises(polywall.ScenarioError) as e:
        polywall.load_scenario(missing)
    code, _, err = run_polywall(exe, "run", missing)
    assert code == 2
    assert str(e.value) == cli_message(err, "run")


def test_docstrings_everywhere():
    for name in ["load_scenario", "parse_scenario", "simulate", "Scenario", "Result", "ScenarioError",
                 "SimulationError"]:
        assert len(getattr(polywall, name).__doc__ or "") > 40, name
    for cls in [polywall.Scenario, polywall.Result]:
        for attr, value in vars(cls).items():
            if not attr.startswith("_"):
                assert value.__doc__, f"{cls.__name__}.{attr}"


def test_stub_names_what_the_module_has():
    stub = (pathlib.Path(__file__).resolve().parents[2] / "python" / "polywall.pyi").read_text()
    public = [n for n in dir(polywall) if not n.startswith("_")]
    for name in public:
        assert f"def {name}(" in stub or f"class {name}" in stub, name
    for cls in [polywall.Scenario, polywall.Result]:
        for attr in vars(cls):
            if not attr.startswith("_"):
                assert f"def {attr}(" in stub, f"{cls.__name__}.{attr}"


def test_with_values_on_nested_and_list_paths(small_path):
    sc = polywall.load_scenario(small_path)
    sc2 = sc.with_values({"methods.polygon_wall.k_w": 0.2, "obstacles[0].vertices[1][0]": 47.5,
                          "swarm.rows": np.int64(4)})
    doc = json.loads(sc2.text)
    assert doc["methods"]["polygon_wall"]["k_w"] == 0.2
    assert doc["obstacles"][0]["vertices"][1] == [47.5, 169.0]
    assert sc2.robots == 4 * 6
    assert sc2.hash != sc.hash
    assert json.loads(sc.text) == json.loads(SMALL.read_text())  # the original is unchanged
    # The same values written into the file by hand give the same scenario.
    by_hand = json.loads(SMALL.read_text())
    by_hand["methods"]["polygon_wall"]["k_w"] = 0.2
    by_hand["obstacles"][0]["vertices"][1][0] = 47.5
    by_hand["swarm"]["rows"] = 4
    assert polywall.parse_scenario(json.dumps(by_hand), source=small_path).hash == sc2.hash


def test_with_values_sets_an_optional_key(small_path):
    sc = polywall.load_scenario(small_path).with_values({"methods.potential.theta_s": 1.0})
    assert json.loads(sc.text)["methods"]["potential"]["theta_s"] == 1.0


def test_with_values_on_unknown_paths(small_path):
    sc = polywall.load_scenario(small_path)
    with pytest.raises(polywall.ScenarioError) as e:
        sc.with_values({"methods.polygon_wall.kw": 0.2})
    assert "methods.polygon_wall.kw" in str(e.value) and "k_w" in str(e.value)
    with pytest.raises(polywall.ScenarioError) as e:
        sc.with_values({"obstacles[3].vertices[0][1]": 1.0})
    assert "obstacles[3]" in str(e.value)
    with pytest.raises(polywall.ScenarioError) as e:
        sc.with_values({"contrl.k_g": 1.0})
    assert "contrl" in str(e.value) and "control" in str(e.value)
    with pytest.raises(polywall.ScenarioError) as e:
        sc.with_values({"swarm.spacing": -1.0})  # a path that exists, a value the scenario rejects
    assert "swarm.spacing" in str(e.value)
    with pytest.raises(polywall.ScenarioError, match="swarm.spacing"):
        sc.with_values({"swarm.spacing": float("nan")})
