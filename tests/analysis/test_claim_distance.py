"""Claims with ``distance_from``: the distance between two runs' metrics, per run or per paired sweep point."""

import csv
import json

import pytest
from pydantic import ValidationError

from pfnav.analysis.claims import evaluate
from pfnav.spec.model import ClaimSpec

END = ["final_state.x", "final_state.y"]


def distance_claim(**kw):
    base = {"kind": "check", "metric": "end_point_distance", "op": "ge", "value": 0.1, "claim": "ends elsewhere",
            "distance_from": {"run": "p/other", "metrics": END}}
    return ClaimSpec(**{**base, **kw})


def write_sweep(path, rows):
    path.mkdir(parents=True, exist_ok=True)
    with open(path / "sweep.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def point(x, y, goal, status="ok"):
    return {"status": status, "final_state": {"x": x, "y": y}, "parameters": {"controller.goal[0]": goal}}


def test_single_run_distance_is_euclidean_over_the_metrics(tmp_path):
    (tmp_path / "p" / "other").mkdir(parents=True)
    (tmp_path / "p" / "other" / "metrics.json").write_text(json.dumps({"final_state": {"x": 1.0, "y": 1.0}}))
    far = evaluate(distance_claim(), {"final_state": {"x": 1.3, "y": 1.4}}, out=tmp_path)
    assert far.passed and far.measured == pytest.approx(0.5) and "p/other" in far.expected
    near = evaluate(distance_claim(), {"final_state": {"x": 1.05, "y": 1.0}}, out=tmp_path)
    assert not near.passed and near.measured == pytest.approx(0.05)
    missing = evaluate(distance_claim(distance_from={"run": "p/absent", "metrics": END}), {}, out=tmp_path)
    assert not missing.passed and "run p/absent first" in missing.expected


def test_sweep_rows_are_paired_by_index_and_parameters(tmp_path):
    write_sweep(tmp_path / "p" / "other", [
        {"index": "0", "controller.goal[0]": "1.5", "status": "ok", "final_state.x": "1.0", "final_state.y": "1.0"},
        {"index": "1", "controller.goal[0]": "2.5", "status": "ok", "final_state.x": "1.0", "final_state.y": "1.0"},
        {"index": "2", "controller.goal[0]": "3.5", "status": "failed", "final_state.x": "", "final_state.y": ""},
    ])
    rate = distance_claim(over="rate", min_rate=0.3, max_rate=0.4)
    points = [point(1.0, 1.2, 1.5), point(1.0, 1.0, 2.5), point(0.0, 0.0, 3.5)]
    result = evaluate(rate, {}, points, out=tmp_path)
    assert result.passed and result.measured.startswith("1/3 =")  # a failed point counts as not passing
    assert not evaluate(distance_claim(over="rate", min_rate=0.5), {}, points, out=tmp_path).passed
    shifted = [point(1.0, 1.2, 1.5), point(1.0, 1.0, 2.6), point(0.0, 0.0, 3.5)]
    unpaired = evaluate(rate, {}, shifted, out=tmp_path)
    assert not unpaired.passed and "cannot pair point 1: controller.goal[0]" in unpaired.expected
    short = evaluate(rate, {}, points[:2], out=tmp_path)
    assert not short.passed and "2 points here, 3 in p/other" in short.expected


def test_a_distance_claim_compares_with_a_number():
    with pytest.raises(ValidationError, match="distance"):
        distance_claim(op="eq")
    with pytest.raises(ValidationError, match="distance"):
        distance_claim(value=None, value_from={"run": "p/x"})


def test_paired_value_from_compares_each_point_with_its_own_reference(tmp_path):
    write_sweep(tmp_path / "p" / "smooth", [
        {"index": "0", "controller.goal[0]": "1.5", "status": "ok", "path_jitter": "0.1"},
        {"index": "1", "controller.goal[0]": "2.5", "status": "ok", "path_jitter": "0.4"},
    ])
    shakier = ClaimSpec(kind="check", metric="path_jitter", op="gt", claim="shakier", over="rate", min_rate=1.0,
                        value_from={"run": "p/smooth", "factor": 2.0, "paired": True})
    points = [{"status": "ok", "path_jitter": 0.3, "parameters": {"controller.goal[0]": 1.5}},
              {"status": "ok", "path_jitter": 0.5, "parameters": {"controller.goal[0]": 2.5}}]
    result = evaluate(shakier, {}, points, out=tmp_path)  # 0.3 > 2 x 0.1 but 0.5 < 2 x 0.4
    assert not result.passed and result.measured.startswith("1/2") and "of the same point" in result.expected
    points[1]["path_jitter"] = 0.9
    assert evaluate(shakier, {}, points, out=tmp_path).passed
    points[1]["parameters"] = {"controller.goal[0]": 2.0}
    unpaired = evaluate(shakier, {}, points, out=tmp_path)
    assert not unpaired.passed and "cannot pair point 1" in unpaired.expected
    with pytest.raises(ValidationError, match="paired"):
        ClaimSpec(kind="check", metric="path_jitter", op="gt", claim="x", value_from={"run": "p/s", "paired": True})
