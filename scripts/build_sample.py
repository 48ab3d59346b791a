"""Build the sample face that ``facerig demo`` rigs: ``samples/face.ply``.

A head of the MakeHuman base mesh (CC0) given another identity by its own face-shape modifier
targets (seeded), re-meshed isotropically so that nothing of the base mesh's topology is left,
with its eyeballs, scaled to metres and moved as a scan might come. Rebuilding gives the same
bytes.

    python scripts/build_sample.py [--wheel anny-0.6.2-py3-none-any.whl] [--out samples/face.ply]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from devkit.makehuman import METERS_PER_UNIT, AnnyWheel, default_wheel_path, synthetic_head  # noqa: E402
from facerig.io.atomic import atomic_write  # noqa: E402

SEED = 20261213
#: where the sample sits, in metres: a head 1.6 m up, a little off the origin, as a scan might be
OFFSET = np.array([0.02, 1.55, 0.01])


def build(wheel_path: Path, out: Path) -> Path:
    mesh, _ = synthetic_head(AnnyWheel(wheel_path), SEED, "human", remesh=True, expressions=False)
    v = mesh.vertices * METERS_PER_UNIT
    v = v - v.mean(axis=0) + OFFSET
    tm = mesh.trimesh.copy()
    tm.vertices = np.round(v, 6)
    data = tm.export(file_type="ply", encoding="binary")
    return atomic_write(out, lambda tmp: tmp.write_bytes(data))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--wheel", type=Path, default=None, help="the anny 0.6.2 wheel (default: .cache/anny/)")
    ap.add_argument("--out", type=Path, default=ROOT / "samples" / "face.ply")
    a = ap.parse_args(argv)
    wheel = a.wheel or default_wheel_path()
    if wheel is None:
        print("build_sample: the anny wheel is missing; run `bash .ci/anny.sh` first", file=sys.stderr)
        return 2
    print(f"wrote {build(wheel, a.out)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
