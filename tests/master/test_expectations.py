"""Scenario expectations (``[[expect]]``, master.expectations): what is refused, how each kind is
judged, the JUnit file CI systems read, and ``hsv run``'s table and exit status."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
from lxml import etree

from hsv_cosim.master import expectations as ex
from hsv_cosim.master.cli import main
from hsv_cosim.master.scenario import ScenarioError, load_scenario
from tests.master.test_scenario import IMPLICIT, scenario

SRC = "s.toml"


@pytest.mark.parametrize("table, message", [
    ({"variable": "m1.x"}, r": give exactly one of within, final, trend, "
                           r"converged, wall_time \(found none\)"),
    ({"variable": "m1.x", "within": [0, 1], "final": 1.0}, r"exactly one of .* \(found \['within', 'final'\]\)"),
    ({"within": [0, 1]}, r"a 'within' expectation needs 'variable'"),
    ({"variable": "x", "within": [0, 1]}, r"variable = 'x': give 'component.variable'"),
    ({"variable": "m1.x", "within": [1, 0]}, r"within = \[1, 0\]: the upper end is below"),
    ({"variable": "m1.x", "within": [0, "a"]}, r"within = \[0, 'a'\]: give a finite number at each end"),
    ({"variable": "m1.x", "within": [0]}, r"within = \[0\]: give \[lower, upper\]"),
    ({"variable": "m1.x", "final": float("nan")}, r"final = nan: give a finite number"),
    ({"variable": "m1.x", "final": 1.0, "tolerance": -1}, r"tolerance = -1: must not be negative"),
    ({"variable": "m1.x", "final": 1.0, "during": [0, 1]}, r"unknown keys \['during'\] for a "
                                                           r"'final' expectation"),
    ({"variable": "m1.x", "trend": "up"}, r"trend = 'up': give 'increasing' or 'decreasing'"),
    ({"converged": False}, r"converged = False: the only expectation is true"),
    ({"wall_time": 0}, r"wall_time = 0: give seconds > 0"),
    ({"converged": True, "reason": 3}, r"reason = 3: give a string"),
])
def test_a_malformed_expectation_names_the_file_the_table_and_the_key(table, message):
    with pytest.raises(ex.ExpectationError, match=rf"^s\.toml: \[\[expect\]\] 1.*{message}"):
        ex.expectations_from_toml([table], SRC)


def test_names_are_unique_and_made_from_what_is_checked():
    got = ex.expectations_from_toml([{"variable": "m1.x", "within": [-1, 1], "during": [0, 2]},
                                     {"variable": "m1.x", "final": 0.5, "tolerance": 0.1},
                                     {"converged": True}], SRC)
    assert [e.name for e in got] == ["m1.x within [-1, 1] during [0, 2] s",
                                     "final m1.x = 0.5 ± 0.1", "every window converged"]
    with pytest.raises(ex.ExpectationError, match=r"names used twice: \['a'\]"):
        ex.expectations_from_toml([{"name": "a", "converged": True},
                                   {"name": "a", "wall_time": 1.0}], SRC)


@pytest.fixture
def results(tmp_path):
    """x = t^2 - t on t = 0, 0.1, ..., 2 (falls to -0.25 at 0.5, then rises to 2), and a window
    log of 20 windows of which the 7th was retried."""
    csv = tmp_path / "r.csv"
    rows = [(k / 10, (k / 10) ** 2 - k / 10) for k in range(21)]
    csv.write_text('"time","m1.x"\n' + "".join(f"{t!r},{x!r}\n" for t, x in rows))
    log = tmp_path / "r.log.jsonl"
    log.write_text("".join(json.dumps({"t": k / 10, "windows": 2 if k == 6 else 1,
                                       "rejections": ["m2 returned fmi2Discard"] if k == 6 else []})
                           + "\n" for k in range(20)))
    return csv, log


@pytest.mark.parametrize("table, passed, detail", [
    ({"within": [-0.25, 2.0]}, True, "range -0.25 to 2"),
    ({"within": [-0.2, 2.0]}, False, "-0.21 at t = 0.3 s (first of 5 values outside"),
    ({"within": [0.0, 2.0], "during": [1.0, 2.0]}, True, "range 0 to 2"),
    ({"within": [0.0, 2.0], "during": [5.0, 6.0]}, False, "no recorded time in [5, 6] s"),
    ({"final": 2.0, "tolerance": 1e-9}, True, "2 at t = 2 s"),
    ({"final": 1.9, "tolerance": 0.05}, False, "off by +0.1"),
    ({"trend": "increasing", "during": [0.5, 2.0]}, True, "-0.25 to 2"),
    ({"trend": "increasing"}, False, "reverses by 0.09 between t = 0 and 0.1 s"),
    ({"trend": "increasing", "tolerance": 0.1}, True, "0 to 2"),
    ({"trend": "decreasing", "during": [0.0, 0.5]}, True, "0 to -0.25"),
])
def test_each_kind_is_judged_on_the_recorded_series(results, table, passed, detail):
    e = ex.expectations_from_toml([{"variable": "m1.x", **table}], SRC)
    (o,) = ex.evaluate(e, results[0])
    assert o.passed is passed and detail in o.detail, o.detail


def test_a_retried_window_fails_converged_and_a_missing_column_fails_by_name(results):
    csv, log = results
    e = ex.expectations_from_toml([{"converged": True}, {"variable": "m9.y", "within": [0, 1]}],
                                  SRC)
    conv, missing = ex.evaluate(e, csv, log)
    assert not conv.passed and "1 of 20 windows retried, the first at t = 0.6 s: m2 returned" \
        in conv.detail
    assert not missing.passed and missing.detail == f"m9.y is not in {csv}"
    log.write_text(json.dumps({"t": 0.0, "windows": 1, "rejections": []}) + "\n")
    assert ex.evaluate(e[:1], csv, log)[0].passed


def test_the_wall_time_budget_is_a_warning_in_the_table_and_the_junit_file(results, tmp_path):
    csv, log = results
    e = ex.expectations_from_toml([{"wall_time": 1.0, "reason": "machines differ"},
                                   {"variable": "m1.x", "within": [-1, 1],
                                    "reason": "x stays near the origin"},
                                   {"variable": "m1.x", "final": 2.0}], SRC)
    outcomes = ex.evaluate(e, csv, log, {"wall_time": 5.0})
    assert [o.status for o in outcomes] == ["WARN", "FAIL", "pass"]
    assert [o.expectation.name for o in ex.failed(outcomes)] == ["m1.x within [-1, 1]"]
    text = ex.table(outcomes)
    assert text.splitlines()[-1] == "1 passed, 1 failed, 1 warnings"
    junit = etree.parse(str(ex.write_junit(outcomes, tmp_path / "j.xml", "s", 5.0)))
    suite = junit.getroot().find("testsuite")
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors")) == ("3", "1", "0")
    cases = suite.findall("testcase")
    assert [c.get("name") for c in cases] == [o.expectation.name for o in outcomes]
    assert cases[0].find("failure") is None and "warning: 5 s" in cases[0].find("system-out").text
    assert "x stays near the origin" in cases[1].find("failure").text
    assert cases[2].find("failure") is None


# ---------------------------------------------------------------- hsv run, end to end
# the implicit two-mass run of test_scenario, recording only m1.v
RUN = IMPLICIT + '[output]\nvariables = ["m1.v"]\n'
# the two undamped masses start with the first one displaced by 1 m: the energy of that
# displacement bounds both positions; the first mass swings through zero within the run
PASSING = """
[[expect]]
variable = "m1.x"
within = [-1.5, 1.5]
reason = "energy: 1/2 k x0^2 bounds the amplitude"
[[expect]]
converged = true
[[expect]]
wall_time = 1e-6
"""
FAILING = """
[[expect]]
variable = "m1.x"
within = [0.0, 1.5]
reason = "wrong on purpose: the mass swings through zero"
"""


def _scenario(tmp_path, test_fmus, body: str) -> Path:
    return scenario(tmp_path, test_fmus, RUN + body)


@pytest.mark.parametrize("body, status, last", [
    (PASSING, 0, "2 passed, 0 failed, 1 warnings"), (FAILING, ex.EXIT_FAILED,
                                                     "0 passed, 1 failed, 0 warnings")])
def test_hsv_run_prints_the_table_writes_junit_and_exits_on_a_failure(
        tmp_path, test_fmus, capsys, body, status, last):
    path = _scenario(tmp_path, test_fmus, body)
    assert main(["run", str(path), "--quiet"]) == status
    out = capsys.readouterr().out
    assert out.rstrip().splitlines()[-1] == last, out
    junit = tmp_path / "results" / "s.junit.xml"
    suite = etree.parse(str(junit)).getroot().find("testsuite")
    assert suite.get("failures") == ("0" if status == 0 else "1")
    # the expectation's variable is recorded although [output] does not name it
    assert '"m1.x"' in (tmp_path / "results" / "s.csv").read_text().splitlines()[0]


def test_a_malformed_expectation_is_refused_before_the_run(tmp_path, test_fmus):
    path = _scenario(tmp_path, test_fmus, '[[expect]]\nvariable = "m1.x"\ntrend = "up"\n')
    with pytest.raises(ScenarioError, match=r"s\.toml: \[\[expect\]\] 1 trend = 'up'"):
        load_scenario(path)


@pytest.mark.parametrize("name", ["ic3x_rigid_glide", "ic3x_aeroelastic_doublet"])
def test_shipped_scenarios_state_reasoned_expectations(name):
    from hsv_cosim.master.shipped import scenarios_dir
    sc = load_scenario(scenarios_dir() / f"{name}.toml")
    kinds = {e.kind for e in sc.expectations}
    assert {"within", "converged"} <= kinds
    assert all(e.reason for e in sc.expectations)
