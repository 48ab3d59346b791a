"""Review page size and speed: a rigged ~50k-vertex head, its page written and opened in headless
Chromium (Debian's chromium through Playwright, software WebGL) from file:// with no network.

    python benchmarks/review.py [--subdivisions 6] [--seeds 0 1] [--repeat 3] [--out benchmarks/results/review.json]

For each head (procedural human heads, subdivision 6: about 46k vertices; seed 0 and seed 1,
nothing here is tuned on either) rigged from the built-in human reference, the page is written
with 8 and with 4 influences a vertex. Measured: the page's size (and the GLB inside it),
the time to write it (with and without the registration pictures), and the time to interactive:
from navigation start to ``<body data-ready>`` (the model drawn, handles placed), the median of
``--repeat`` fresh page loads, with the page's own split (GLB parsed, first frame).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from devkit.browser import browser, open_page  # noqa: E402
from devkit.procedural import procedural_head  # noqa: E402
from facerig.outputs.review import write_review  # noqa: E402
from facerig.outputs.review.page import result_glb  # noqa: E402
from facerig.references.registry import load_reference  # noqa: E402
from facerig.rig import rig_face  # noqa: E402


def measure_load(b, page_path: Path, repeat: int) -> dict:
    walls, ready, parse, first = [], [], [], []
    for _ in range(repeat):
        t0 = time.perf_counter()
        page, log = open_page(b, page_path.as_uri(), width=1280, height=800, timeout_ms=120000)
        walls.append(time.perf_counter() - t0)
        if log.problems():
            raise RuntimeError(f"{page_path}: {log.problems()}")
        t = page.evaluate("window.facerig.timings")  # milliseconds since navigation start
        ready.append(t["ready_ms"] / 1000)
        parse.append(t["parse_ms"] / 1000)
        first.append(t["first_frame_ms"] / 1000)
        page.context.close()
    med = statistics.median
    return {
        "interactive_s": med(ready),
        "wall_s": med(walls),
        "glb_parsed_s": med(parse),
        "first_frame_s": med(first),
        "runs": repeat,
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--subdivisions", type=int, default=6)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "review.json"))
    args = ap.parse_args(argv)

    reference = load_reference("human")
    rows, failures = [], []
    with tempfile.TemporaryDirectory() as tmp, browser() as b:
        for seed in args.seeds:
            target, _ = procedural_head(seed, "human", subdivisions=args.subdivisions)
            t0 = time.perf_counter()
            result = rig_face(target, reference)
            rig_s = time.perf_counter() - t0
            for k in (8, 4):
                path = Path(tmp) / f"head{seed}_{k}.html"
                try:
                    t0 = time.perf_counter()
                    write_review(result, path, reference=reference, max_influences=k, pictures=False)
                    bare_s = time.perf_counter() - t0
                    t0 = time.perf_counter()
                    write_review(result, path, reference=reference, max_influences=k)
                    write_s = time.perf_counter() - t0
                    glb = len(result_glb(result, max_influences=k).glb)
                    load = measure_load(b, path, args.repeat)
                except Exception as exc:  # a failure is reported, not hidden
                    failures.append({"seed": seed, "influences": k, "error": f"{exc.__class__.__name__}: {exc}"})
                    continue
                rows.append(
                    {
                        "seed": seed,
                        "vertices": int(target.n_vertices),
                        "triangles": int(target.n_triangles),
                        "influences": k,
                        "page_mb": path.stat().st_size / 1e6,
                        "glb_mb": glb / 1e6,
                        "rig_s": rig_s,
                        "write_s": write_s,
                        "write_without_pictures_s": bare_s,
                        **load,
                    }
                )
    print(
        f"{'seed':>4} {'vertices':>8} {'infl':>4} {'page MB':>8} {'GLB MB':>7} {'write s':>8} {'no pics':>8} "
        f"{'interactive s':>13} {'GLB parsed':>10} {'1st frame':>9} {'wall s':>7}"
    )
    for r in rows:
        print(
            f"{r['seed']:>4} {r['vertices']:>8} {r['influences']:>4} {r['page_mb']:>8.2f} {r['glb_mb']:>7.2f} "
            f"{r['write_s']:>8.2f} {r['write_without_pictures_s']:>8.2f} {r['interactive_s']:>13.2f} "
            f"{r['glb_parsed_s']:>10.2f} {r['first_frame_s']:>9.2f} {r['wall_s']:>7.2f}"
        )
    for f in failures:
        print(f"FAILED seed {f['seed']}, {f['influences']} influences: {f['error']}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"rows": rows, "failures": failures}, indent=1) + "\n")
    print(f"wrote {out}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
