"""Write the README's result tables from the committed benchmark results.

Each table sits in README.md between ``<!-- results:NAME -->`` and ``<!-- /results:NAME -->``
and is made from ``benchmarks/results/NAME.json`` (written by ``benchmarks/NAME.py``), with
the commit, date and machine the numbers were measured on. Never edit a table by hand: rerun the
benchmark, then this script.

    python scripts/readme_tables.py          # rewrite the tables in README.md
    python scripts/readme_tables.py --check  # exit 1 when README.md and the results disagree
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
RESULTS = ROOT / "benchmarks" / "results"

COMBINATIONS = {
    "face/face": "ICT face / face",
    "face/whole": "ICT face / whole head",
    "whole/face": "ICT whole head / face",
    "whole/whole": "ICT whole head / whole head",
    "human/face": "built-in human / face",
    "human/whole": "built-in human / whole head",
}


def load(name: str) -> dict:
    return json.loads((RESULTS / f"{name}.json").read_text())


def provenance(doc: dict) -> str:
    """ "commit 1234567 (2026-12-16; 2 cores, Intel ..., load 6.3 at the start)"."""
    run = doc["run"]
    m = run["machine"]
    load_avg = (m.get("load_average_at_start") or [None])[0]
    busy = f", load {load_avg:.1f} at the start" if load_avg is not None else ""
    dirty = " with uncommitted changes" if run.get("uncommitted_changes") else ""
    return f"commit {str(run['commit'])[:7]}{dirty} ({run['date'][:10]}; {m['cores']} cores, {m['cpu']}{busy})"


def _seeds(doc: dict) -> tuple[str, str]:
    roles = {d["role"]: s for s, d in doc["seeds"].items()}
    return roles["tuning"], roles["held out"]


def _f(x, fmt):
    return "-" if x is None else format(x, fmt)


#: The variants of the method the accuracy benchmark measures (``--variant``), in table order,
#: each from its own result file.
ACCURACY_VARIANTS = {
    "paper": ("accuracy-paper", "paper"),
    "registration": ("accuracy-registration", "registration"),
    "refined": ("accuracy", "refined (default)"),
    "meshmonk": ("accuracy-meshmonk", "MeshMonk"),
}


def accuracy_variants(doc: dict) -> dict:
    """``{variant: result}``: ``doc`` (the default, refined) and the other variants' committed
    results beside it."""
    out = {}
    for key, (name, _) in ACCURACY_VARIANTS.items():
        if key == "refined":
            out[key] = doc
        elif (RESULTS / f"{name}.json").is_file():
            out[key] = load(name)
    return out


def _variant_label(variant: str, doc: dict, n: int) -> str:
    """The variant's name, with its target count when it ran on fewer targets than the table."""
    label = ACCURACY_VARIANTS[variant][1]
    m = doc["run"]["options"]["targets"]
    return label if m == n else f"{label} ({m} targets)"


def accuracy_table(doc: dict) -> str:
    tune, held = _seeds(doc)
    n = doc["run"]["options"]["targets"]
    res = doc["run"]["options"]["resolution"]
    variants = accuracy_variants(doc)
    lines = [
        f"Measured at {res}^2 on {n} targets of the seed the method was tuned on ({tune}) and {n} of a seed no "
        f"tuning has looked at ({held}), for each variant of the method (`--variant`): "
        + "; ".join(f"{_variant_label(k, d, n)} on {provenance(d)}" for k, d in variants.items())
        + f". Failed runs count as {doc['failed_runs_count_as']}.",
        "",
        f"| reference / target | method | mean, seed {tune} | worst, seed {tune} | mean, seed {held} "
        f"| median, seed {held} | worst, seed {held} | failed | mean error, % of diagonal | worst FP, % of diagonal "
        "| mean error, cm | seconds per rig |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for key, label in COMBINATIONS.items():
        for variant, d in variants.items():
            a, b = d["seeds"][tune]["combinations"].get(key), d["seeds"][held]["combinations"].get(key)
            if a is None or b is None:
                continue
            lines.append(
                f"| {label} | {_variant_label(variant, d, n)} | {_f(a['metric_mean'], '.3f')} "
                f"| {_f(a['metric_max'], '.2f')} | {_f(b['metric_mean'], '.3f')} | {_f(b['metric_median'], '.3f')} "
                f"| {_f(b['metric_max'], '.2f')} | {a['failed'] + b['failed']} "
                f"| {_f(a['mean_pct'], '.2f')} / {_f(b['mean_pct'], '.2f')} "
                f"| {_f(a['worst_pct'], '.2f')} / {_f(b['worst_pct'], '.2f')} "
                f"| {_f(a['mean_cm'], '.2f')} / {_f(b['mean_cm'], '.2f')} "
                f"| {_f(a.get('seconds_mean'), '.1f')} / {_f(b.get('seconds_mean'), '.1f')} |"
            )
    lines.append("")
    lines.append(
        f"(metric: the sum of the 20 feature-point errors over the target's bounding-box diagonal; errors and "
        f"seconds: seed {tune} / seed {held}; seconds are wall-clock on the loaded machine named above.)"
    )
    extra = [_invariance_line(k, d, tune, held) for k, d in variants.items()]
    extra = [x for x in extra if x]
    if extra:
        lines += ["", *extra]
    return "\n".join(lines)


def _invariance_line(variant: str, doc: dict, tune: str, held: str) -> str:
    parts = []
    inv = [doc["seeds"][s].get("remesh_invariance", {}) for s in (tune, held)]
    if all("fp_max_pct_mean" in x for x in inv):
        parts.append(
            "re-meshed three ways, the most-moving FP of a face moves by "
            + " / ".join(f"{x['fp_max_pct_mean']:.2f} % (worst {x['fp_max_pct_worst']:.2f} %)" for x in inv)
            + ", "
            + " / ".join(f"{100 * x['share_under_0_2_pct']:.0f} %" for x in inv)
            + " of the FP by less than 0.2 %"
        )
    we = [doc["seeds"][s].get("weight_error", {}) for s in (tune, held)]
    if all("mean" in x for x in we):
        parts.append(
            "skin-weight error against the true correspondence "
            + " / ".join(f"{x['mean']:.3f} (p95 {x['p95']:.3f})" for x in we)
        )
    if not parts:
        return ""
    return f"- {ACCURACY_VARIANTS[variant][1]}: " + "; ".join(parts) + f" (seed {tune} / seed {held})."


#: The feature-point table: these combinations, every variant.
FP_COMBINATIONS = ("face/face", "human/face")


def accuracy_fp_table(doc: dict) -> str:
    from facerig.conventions import FP_NAMES

    tune, held = _seeds(doc)
    n = doc["run"]["options"]["targets"]
    variants = accuracy_variants(doc)
    cols = [(c, v) for c in FP_COMBINATIONS for v in variants if c in variants[v]["seeds"][tune]["combinations"]]
    lines = [
        f"Mean error of each feature point, % of the diagonal, seed {tune} / seed {held} (same runs as above).",
        "",
        "| FP | " + " | ".join(f"{COMBINATIONS[c]}, {_variant_label(v, variants[v], n)}" for c, v in cols) + " |",
        "|---|" + "---|" * len(cols),
    ]
    for fp in FP_NAMES:
        cells = []
        for c, v in cols:
            a = variants[v]["seeds"][tune]["combinations"][c]["fp_pct"][fp]
            b = variants[v]["seeds"][held]["combinations"][c]["fp_pct"][fp]
            cells.append(f"{a:.2f} / {b:.2f}")
        lines.append(f"| {fp} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _score(s: dict) -> str:
    failed = f", {s['failed']} failed" if s.get("failed") else ""
    pct = "-" if s.get("accuracy") is None else f"{100 * s['accuracy']:.1f} %"
    return f"{s['correct']}/{s['n']} ({pct}{failed})"


def selection_table(doc: dict) -> str:
    tune, held = _seeds(doc)
    a, b = doc["seeds"][tune], doc["seeds"][held]
    lines = [
        f"The right kind picked, by `python benchmarks/selection.py` on {provenance(doc)}. A failed selection "
        f"counts as {doc['failed_faces_count_as']}.",
        "",
        f"| faces | seed offset {tune} (tuning) | seed offset {held} (held out) |",
        "|---|---|---|",
    ]
    for src in a["by_source"]:
        other = b["by_source"].get(src, {"correct": 0, "n": 0})
        lines.append(f"| {src} | {_score(a['by_source'][src])} | {_score(other)} |")
    lines.append(f"| **all labelled faces** | **{_score(a)}** | **{_score(b)}** |")
    toons = doc.get("toon_heads")
    if toons and toons["n"]:
        lines.append(f"| cartoon / toon heads (`devkit.toon`, another generator) | | {_score(toons)} |")
    real = doc["real_meshes"]
    if real["rows"]:
        lines.append(f"| real heads of `../shared/data/faces` | | {_score(real['heads'])} |")
    lines += ["", "| real mesh | kind | picked | similarity |", "|---|---|---|---|"]
    for r in real["rows"]:
        name = f"`{r['mesh']}`" + (" (whole body: not counted)" if r["whole_body"] else "")
        if "error" in r:
            lines.append(f"| {name} | {r['label']} | failed: {r['error']} | |")
            continue
        mark = "" if r["picked_kind"] == r["label"] else " (wrong)"
        sims = ", ".join(f"{k} {v:.3f}" for k, v in r["similarity"].items())
        lines.append(f"| {name} | {r['label']} | {r['picked']}{mark} | {sims} |")
    return "\n".join(lines)


AUTHORING_ROWS = (
    ("gaussian", "straight-line Gaussian (baseline)"),
    ("geodesic", "geodesic Gaussian"),
    ("biharmonic", "biharmonic, the shipped reach (chosen on every expression)"),
    ("biharmonic, every FP alike", "biharmonic, every feature point alike"),
    ("biharmonic, reach retuned on the tuning half", "**biharmonic, reach chosen on the tuning half**"),
)


def authoring_table(doc: dict) -> str:
    faces = doc["faces"]
    names = {"ict": "ICT narrow face", "makehuman": "MakeHuman head"}
    keys = [k for k in ("ict", "makehuman") if k in faces]
    held = {k: len(v) for k, v in doc["split"]["held_out"].items()}
    count = {k: len(faces[k]["biharmonic"]["per_expression"]) for k in keys}
    lines = [
        f"Share of the expression motion explained, by `python benchmarks/authoring.py` on {provenance(doc)}. "
        f"The expressions are split in halves, mirror twins together and the same names on both faces; held "
        f"out: " + ", ".join(f"{held[k]} of the {names[k]}'s {count[k]}" for k in keys) + ".",
        "",
        "| weights | " + " | ".join(f"{names[k]}, tuning half | {names[k]}, held-out half" for k in keys) + " |",
        "|---|" + "---|---|" * len(keys),
    ]
    for key, label in AUTHORING_ROWS:
        if all(key in faces[k] for k in keys):
            cells = " | ".join(
                f"{100 * faces[k][key]['share_tuning']:.1f} % | {100 * faces[k][key]['share_held_out']:.1f} %"
                for k in keys
            )
            lines.append(f"| {label} | {cells} |")
    if all("fitted_ceiling" in faces[k] for k in keys):
        cells = "".join(f" | | {100 * faces[k]['fitted_ceiling']['free_held_out']:.1f} %" for k in keys)
        lines.append(f"| weights fitted to the held-out expressions themselves (the ceiling){cells} |")
    return "\n".join(lines)


def speed_table(doc: dict) -> str:
    opts = doc["run"]["options"]
    before = {(r["size"], r["resolution"]): r for r in doc.get("before", {}).get("rows", [])}
    lines = [
        f"`python benchmarks/speed.py` on {provenance(doc)}: the scan {opts['scan']} at each size, "
        f"the median of the runs given (each in a fresh process), reference `{opts['reference']}`, GLB out. "
        "Ratio: the rig over the I/O floor (trimesh load + the same GLB written with pygltflib), wall clock "
        "and CPU time.",
        "",
        "| triangles | depth res | runs | rig, s | load, s | pose, s | floor, s | ratio | CPU ratio | peak RSS, MB "
        "| floor RSS, MB | largest stages, s | before: rig, s / ratio / RSS, MB |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in doc["rows"]:
        st = r["rig"]["stages"]
        stages = sorted(((k, v) for k, v in st.items() if k not in ("load", "pose")), key=lambda kv: -kv[1])[:3]
        top = ", ".join(f"{k} {v:.1f}" for k, v in stages)
        b = before.get((r["size"], r["resolution"]))
        was = f"{b['rig']['total']:.1f} / {b['ratio']:.0f}x / {b['rig']['peak_rss_mb']:.0f}" if b else "-"
        pose = f"{st['pose']:.1f}" if "pose" in st else "-"
        lines.append(
            f"| {r['size']} | {r['resolution']} | {r.get('runs', opts['repeat'])} | {r['rig']['total']:.1f} | "
            f"{st['load']:.2f} | {pose} | {r['floor']['total']:.2f} | "
            f"{r['ratio']:.0f}x | {r['cpu_ratio']:.0f}x | {r['rig']['peak_rss_mb']:.0f} | "
            f"{r['floor']['peak_rss_mb']:.0f} | {top} | {was} |"
        )
    slopes = [f"{s:.2f} at {res}^2" for res, s in doc["slopes"].items() if s is not None]
    if slopes:
        was = [f"{s:.2f}" for s in doc.get("before", {}).get("slopes", {}).values() if s is not None]
        lines += ["", f"Log-log slope of the rig's time against triangles, 100k to 1.5M: {', '.join(slopes)}"]
        lines[-1] += f" (before: {', '.join(was)})." if was else "."
    if "before" in doc:
        run = doc["before"]["run"]
        m, load_avg = run["machine"], (run["machine"].get("load_average_at_start") or [None])[0]
        busy = f", load {load_avg:.1f} at the start" if load_avg is not None else ""
        where = f"{run['date'][:10]}; {m['cores']} cores, {m['cpu']}{busy}"
        lines += ["", f"Before: {doc['before']['source']} ({where})."]
    missed = [name for name, ok in doc["targets"].items() if not ok]
    met = [name for name, ok in doc["targets"].items() if ok]
    lines += ["", f"Issue targets met: {', '.join(met) or 'none'}; not met: {', '.join(missed) or 'none'}."]
    return "\n".join(lines)


POSE_KINDS = {
    "ict": "ICT identities (ICT reference)",
    "procedural_human": "procedural human (procedural reference)",
    "procedural_cartoon": "procedural cartoon (procedural reference)",
    "makehuman": "MakeHuman head (built-in human)",
    "synthetic": "all synthetic",
    "all": "**all**",
}


def pose_table(doc: dict) -> str:
    opts = doc["run"]["options"]
    lines = [
        f"`python benchmarks/pose.py` on {provenance(doc)}: {opts['ict']} ICT and {opts['synthetic']} procedural "
        f"targets a seed (and half as many MakeHuman heads) at {opts['resolution']} px, each rigged frontal with "
        "the axes given, frontal with `auto` "
        "and under a seeded random rotation (full SO(3)) and translation with `auto`. Mean FP error in % of the "
        "diagonal; loss: the worst target's rotated minus frontal error (goal: ratio at most 1.2, loss at most "
        "1 point); failed: targets with a rig refused or not registered in one of the three poses.",
        "",
        "| seed | targets | n | failed | frontal, given | frontal, auto | rotated, auto | ratio | worst loss "
        "| rotation error, median / max |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for seed, run in doc["seeds"].items():
        for key, label in POSE_KINDS.items():
            s = run["summary"].get(key)
            if s is None:
                continue
            if "rotated_mean_pct" not in s:
                head = f"| {seed} ({run['role']}) | {label} | {s['targets']} | {s['failed']} |"
                lines.append(head + " - | - | - | - | - | - |")
                continue
            lines.append(
                f"| {seed} ({run['role']}) | {label} | {s['targets']} | {s['failed']} | "
                f"{s['frontal_given_mean_pct']:.2f} % | {s['frontal_auto_mean_pct']:.2f} % | "
                f"{s['rotated_mean_pct']:.2f} % | "
                f"{s['ratio_rotated_to_frontal']:.2f} | {s['worst_loss_points']:+.2f} | "
                f"{s['rotation_error_median_deg']:.1f} / {s['rotation_error_max_deg']:.1f} deg |"
            )
    return "\n".join(lines)


EXPRESSION_ROWS = (
    ("deformation", "**deformation transfer** (the default)"),
    ("copy", "delta copy"),
    ("bbox-nearest", "bounding-box-aligned nearest-vertex copy"),
    ("true-correspondence copy", "delta copy through the true correspondence (the floor)"),
    ("true-frame copy", "delta copy through the method's correspondence in the true frame (its cost alone)"),
    ("deformation at the true scale", "deformation transfer at the true scale (what the size costs)"),
    ("joint fit", "no shapes: the joints' translations fitted to the truth through the transferred stand-in weights"),
)


def expressions_table(doc: dict) -> str:
    tune, held = _seeds(doc)
    t, h = doc["seeds"][tune], doc["seeds"][held]
    opts = doc["run"]["options"]
    lines = [
        f"`python benchmarks/expressions.py` on {provenance(doc)}: the ICT neutral with its "
        f"{len(t['names'])} expressions as the reference, {opts['targets']} other identities a seed re-meshed to "
        f"{opts['triangles']:,} triangles, scaled and moved (measured: {t['measured']} on seed {tune}, "
        f"{h['measured']} on the held-out seed {held}; a target whose registration is refused is a failure, "
        "listed, not measured). Mean relative vertex error (p95), then each region's share of the deformation "
        "transfer's mean.",
        "",
        f"| method | seed {tune} | held out ({held}) |",
        "|---|---|---|",
    ]
    for key, label in EXPRESSION_ROWS:
        if key not in t or key not in h:
            continue
        cells = " | ".join(f"{100 * d[key]['mean']:.1f} % ({100 * d[key]['p95']:.0f} %)" for d in (t, h))
        lines.append(f"| {label} | {cells} |")
    for region in t["regions"]:
        cells = " | ".join(
            f"{100 * d['deformation']['regions'][region]:.1f} points; correspondence off by "
            f"{100 * d['correspondence']['regions'][region]:.2f} % of the diagonal"
            for d in (t, h)
        )
        lines.append(f"| {region} | {cells} |")
    cells = " | ".join(f"{100 * d['correspondence']['mean']:.2f} % of the diagonal" for d in (t, h))
    lines.append(f"| correspondence error, mean | {cells} |")
    for label, prefix in EXPRESSION_KINDS:
        cells = " | ".join(f"{100 * _kind_mean(d, 'deformation', prefix):.1f} %" for d in (t, h))
        lines.append(f"| {label} (deformation transfer) | {cells} |")
    if "per_target" in t and "per_target" in h:
        cells = " | ".join(_per_target(d) for d in (t, h))
        lines.append(f"| each target (deformation transfer; registration confidence) | {cells} |")
    if all("frame_scale" in x for d in (t, h) for x in d.get("per_target", []) if x["status"] == "measured"):
        cells = " | ".join(
            ", ".join(
                f"{x['frame_scale']:.3f} ({x['frame_turn']:.1f}°)" for x in d["per_target"] if x["status"] == "measured"
            )
            for d in (t, h)
        )
        lines.append(f"| each target's shape frame (its scale over the true one, its turn) | {cells} |")
    for pair, label in CROSS_ROWS:
        if pair not in t.get("cross", {}) or pair not in h.get("cross", {}):
            continue
        for key, method in (("deformation", "deformation transfer"), ("bbox-nearest", "bounding-box nearest copy")):
            cells = " | ".join(
                f"{100 * d['cross'][pair][key]['mean']:.0f} % ({100 * d['cross'][pair][key]['fitted']:.0f} % "
                f"amplitude fitted; {d['cross'][pair]['measured']} of {d['cross'][pair]['targets']})"
                for d in (t, h)
            )
            lines.append(f"| {label}, {method} | {cells} |")
    return "\n".join(lines)


#: Expression kinds the table gives apart: (label, name prefix).
EXPRESSION_KINDS = (("blinks", "eyeBlink"), ("lip rolls", "mouthRoll"), ("jaw", "jaw"), ("smiles", "mouthSmile"))
#: The benchmark's cross-model pairs.
CROSS_ROWS = (("makehuman to ict", "MakeHuman head onto ICT"), ("ict to makehuman", "ICT face onto MakeHuman heads"))


def _per_target(seed_doc: dict) -> str:
    """Each target's mean, or its failure: ``9.2 % (0.41), FAILED (refused: confidence 0.02)``."""
    cells = []
    for t in seed_doc["per_target"]:
        if t["status"] == "measured":
            cells.append(f"{100 * t['deformation']:.1f} % ({t['confidence']:.2f})")
        else:
            found = re.search(r"confidence ([0-9.]+) is below", t["reason"])
            cells.append(f"FAILED (refused: confidence {found.group(1)})" if found else "FAILED (refused)")
    return ", ".join(cells)


def _kind_mean(seed_doc: dict, method: str, prefix: str) -> float:
    values = [v for n, v in zip(seed_doc["names"], seed_doc[method]["per_expression_mean"]) if n.startswith(prefix)]
    return sum(values) / len(values)


def invariance_table(doc: dict) -> str:
    """The re-meshing invariance of each seed beside its floor, and the most-moving FP per FP."""
    from facerig.conventions import FP_NAMES

    tune, held = _seeds(doc)
    inv = [doc["seeds"][s]["remesh_invariance"] for s in (tune, held)]
    first = inv[0]
    lines = [
        f"Measured at {doc['run']['options']['resolution']}^2 on {provenance(doc)}: {first['targets']} ICT "
        f"face crops of each seed, each re-meshed to {', '.join(f'{t:,}' for t in first['triangles'])} triangles "
        "and rigged from the ICT face reference; how far each feature point moves between the three rigs "
        "(the largest pairwise distance, % of the diagonal). The floor is the same for the true feature "
        "points projected onto each re-meshed surface.",
        "",
        "| seed | most-moving FP of a face, mean (worst) | FP moving < 0.2 % | floor: most-moving FP (worst) "
        "| floor: FP < 0.2 % | failed |",
        "|---|---|---|---|---|---|",
    ]
    for seed, x in zip((tune, held), inv):
        lines.append(
            f"| {seed} ({doc['seeds'][seed]['role']}) | {x['fp_max_pct_mean']:.2f} % ({x['fp_max_pct_worst']:.2f} %) "
            f"| {100 * x['share_under_0_2_pct']:.0f} % | {x['floor_fp_max_pct_mean']:.2f} % "
            f"({x['floor_fp_max_pct_worst']:.2f} %) | {100 * x['floor_share_under_0_2_pct']:.0f} % | {x['failed']} |"
        )
    lines += [
        "",
        f"| FP | moves at most, seed {tune} / {held} | floor, seed {tune} / {held} |",
        "|---|---|---|",
    ]
    for fp in FP_NAMES:
        lines.append(
            f"| {fp} | {inv[0]['fp_max_pct'][fp]:.2f} / {inv[1]['fp_max_pct'][fp]:.2f} "
            f"| {inv[0]['floor_fp_max_pct'][fp]:.2f} / {inv[1]['floor_fp_max_pct'][fp]:.2f} |"
        )
    return "\n".join(lines)


#: The result file of a table when it is not the table's name.
SOURCES = {"accuracy_fp": "accuracy", "accuracy_invariance": "accuracy-invariance"}
TABLES = {
    "accuracy": accuracy_table,
    "accuracy_fp": accuracy_fp_table,
    "accuracy_invariance": invariance_table,
    "selection": selection_table,
    "authoring": authoring_table,
    "speed": speed_table,
    "pose": pose_table,
    "expressions": expressions_table,
}


def rendered() -> dict:
    """``{name: table}`` from the committed results."""
    return {
        name: make(load(SOURCES.get(name, name)))
        for name, make in TABLES.items()
        if (RESULTS / f"{SOURCES.get(name, name)}.json").is_file()
    }


def _block(name: str) -> re.Pattern:
    return re.compile(rf"(<!-- results:{name} -->\n)(.*?)(<!-- /results:{name} -->)", re.DOTALL)


def readme_tables(text: str) -> dict:
    """``{name: table}`` as README.md has them."""
    return {name: m.group(2).strip("\n") for name in TABLES if (m := _block(name).search(text))}


def write(text: str, tables: dict) -> str:
    for name, table in tables.items():
        pattern = _block(name)
        if not pattern.search(text):
            raise SystemExit(f"README.md has no <!-- results:{name} --> ... <!-- /results:{name} --> block")
        text = pattern.sub(lambda m, t=table: m.group(1) + t + "\n" + m.group(3), text)
    return text


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 when README.md and the results disagree")
    a = ap.parse_args(argv)
    text = README.read_text()
    new = write(text, rendered())
    if a.check:
        if new != text:
            print("README.md's result tables differ from benchmarks/results/: run python scripts/readme_tables.py")
            return 1
        return 0
    if new != text:
        README.write_text(new)
        print("README.md: result tables rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main())
