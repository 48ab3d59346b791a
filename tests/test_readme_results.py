"""The README's result tables are the committed benchmark results, and those results say where,
when and on what they were measured, on a held-out seed beside the tuning one, failures counted."""

import json
from pathlib import Path

import pytest

from benchmarks.common import HELD_OUT_SEED, TUNING_SEED
from scripts import readme_tables

RESULTS = Path(__file__).resolve().parents[1] / "benchmarks" / "results"
BENCHMARKS = (
    "accuracy",
    "accuracy-invariance",
    "selection",
    "authoring",
    "export_speed",
    "speed",
    "animate",
    "expressions",
    "pose",
)


def test_readme_tables_are_the_committed_results():
    readme = readme_tables.readme_tables(readme_tables.README.read_text())
    made = readme_tables.rendered()
    assert set(readme) == set(readme_tables.TABLES) == set(made)
    for name, table in made.items():
        assert readme[name] == table, f"README's {name} table is stale: run python scripts/readme_tables.py"


@pytest.mark.parametrize("name", BENCHMARKS)
def test_every_result_says_where_when_and_what_it_measured(name):
    doc = json.loads((RESULTS / f"{name}.json").read_text())
    run = doc["run"]
    assert len(run["commit"]) == 40 and run["uncommitted_changes"] is False
    assert run["facerig"]["same_code_as_checkout"] is True
    assert run["date"] and run["options"] is not None
    assert run["machine"]["cores"] >= 1 and run["machine"]["cpu"]
    assert {"numpy", "scipy"} <= set(run["versions"])
    assert (RESULTS / f"{name}.json").stat().st_size < 100_000  # small enough to commit


@pytest.mark.parametrize(
    "name", ["accuracy", "accuracy-invariance", "selection", "export_speed", "animate", "expressions", "pose"]
)
def test_every_result_has_the_held_out_seed_beside_the_tuning_one_and_counts_failures(name):
    doc = json.loads((RESULTS / f"{name}.json").read_text())
    roles = {d["role"]: seed for seed, d in doc["seeds"].items()}
    assert roles == {"tuning": str(TUNING_SEED), "held out": str(HELD_OUT_SEED)}
    for part in doc["seeds"].values():
        summaries = part.get("combinations", {}).values() if name == "accuracy" else [part]
        summaries = [part["remesh_invariance"]] if name == "accuracy-invariance" else summaries
        assert all("failed" in s for s in summaries)


def test_authoring_reports_a_held_out_half_and_a_reach_chosen_without_it():
    doc = json.loads((RESULTS / "authoring.json").read_text())
    assert doc["split"]["seed"] == HELD_OUT_SEED and doc["retuned_fp_reach"]
    for face in doc["faces"].values():
        row = face["biharmonic, reach retuned on the tuning half"]
        assert 0 < row["share_held_out"] < 1 and "share_tuning" in row
    tuning_groups = set(doc["split"]["tuning_groups"])
    from benchmarks.authoring import expression_group

    for names in doc["split"]["held_out"].values():
        assert not {expression_group(n) for n in names} & tuning_groups


def test_a_failed_rig_stays_in_the_benchmarks_means_as_its_bounding_box_baseline():
    from benchmarks import locate, pose, stylized

    good, bad = {"mean_pct": 2.0, "baseline_pct": 30.0}, {"error": "InputError: no face", "baseline_pct": 30.0}
    rows = [dict(good, body=b, head_found=1.0, body_found=0.0, fp_in_region=20) for b in locate.BODIES]
    rows += [dict(bad, body=b, head_found=0.5, body_found=0.1, fp_in_region=10) for b in locate.BODIES]
    summary = locate.summarize(rows)
    assert all(s["mean_pct"] == 16.0 and s["failed"] == 1 for s in summary.values())

    done = {"mean_pct": 2.0, "rotation_error_deg": 1.0, "pose_seconds": 0.1}
    rows = [{k: dict(done) for k in pose.LABELS}, {**{k: dict(done) for k in pose.LABELS}, "rotated": bad}]
    summary = pose.summarize(rows)
    assert summary["failed"] == 1 and summary["rotated_mean_pct"] == 16.0 and summary["frontal_given_mean_pct"] == 2.0

    rows = [dict(good, kind="cartoon", variant="frontal", confidence=0.5), dict(bad, kind="cartoon", variant="frontal")]
    cell = stylized.per_kind_table(rows)["cartoon"]["frontal"]
    assert (cell["mean_pct"], cell["worst_pct"], cell["failed"]) == (16.0, 30.0, 1)


def test_the_max_triangles_help_gives_the_measured_memory():
    """``facerig rig --help`` states the peak memory per triangle and at 1.5M triangles that
    the speed benchmark measured (the slope from 100k to 1.5M triangles at 512 px)."""
    import re

    from facerig.cli.main import build_parser

    rows = {r["size"]: r for r in json.loads((RESULTS / "speed.json").read_text())["rows"] if r["resolution"] == 512}
    small, big = rows["100k"], rows["1.5M"]
    per_triangle_kb = (
        1000 * (big["rig"]["peak_rss_mb"] - small["rig"]["peak_rss_mb"]) / (big["triangles"] - small["triangles"])
    )
    rig = build_parser()._subparsers._group_actions[0].choices["rig"]
    text = " ".join(next(a.help for a in rig._actions if a.dest == "max_triangles").split())
    kb = re.search(r"about ([\d.]+) kB a triangle", text)
    gb = re.search(r"([\d.]+) GB at 1\.5M triangles", text)
    assert kb and gb, text
    assert abs(float(kb[1]) - per_triangle_kb) < 0.05 + 1e-9, (text, per_triangle_kb)
    assert abs(float(gb[1]) - big["rig"]["peak_rss_mb"] / 1000) < 0.05 + 1e-9, text
