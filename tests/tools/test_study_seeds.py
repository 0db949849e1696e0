"""scripts/study.sh -seeds 2 on tiny samples under mpirun, end to end: every sample and member
made twice (the second seed's names end in _s2, its samples from seed + 1000), the manifest
naming each run's member and seed, and csl.py and report.py averaging each member over its two
seeds. Runs in a copy of the study's folders (scripts/, examples/study/, tools/) so that a
study in the checkout's examples/study/out is never touched."""
import json
import os
import shutil
import subprocess

import h5py
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POLYDEM = os.environ.get("POLYDEM_EXECUTABLE", os.path.join(ROOT, "build", "polydem"))


@pytest.mark.skipif(not os.access(POLYDEM, os.X_OK), reason="polydem is not built")
def test_two_seeds_per_member_over_two_partitions(tmp_path):
    root = tmp_path / "polydem"
    for folder in ("scripts", "tools"):
        shutil.copytree(os.path.join(ROOT, folder), root / folder)
    shutil.copytree(os.path.join(ROOT, "examples", "study"), root / "examples" / "study",
                    ignore=shutil.ignore_patterns("out"))
    (root / "build").mkdir()
    os.symlink(POLYDEM, root / "build" / "polydem")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    result = subprocess.run(
        ["bash", str(root / "scripts" / "study.sh"), "-np", "2", "-seeds", "2", "-var",
         "particles", "12", "-var", "strain", "0.004", "-var", "every", "100"],
        capture_output=True, text=True, timeout=900, env=env)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    out = root / "examples" / "study" / "out"
    samples = sorted(p.name for p in (out / "samples").glob("*.h5"))
    assert len(samples) == 16 and "dense_200e3.h5" in samples and "dense_200e3_s2.h5" in samples
    with h5py.File(out / "samples" / "dense_200e3.h5") as a, \
            h5py.File(out / "samples" / "dense_200e3_s2.h5") as b:
        keys = [k for k in a.keys()]
        assert keys == [k for k in b.keys()]
    # The two seeds are different samples: their restarts differ.
    assert (out / "samples" / "dense_200e3.h5").read_bytes() != \
        (out / "samples" / "dense_200e3_s2.h5").read_bytes()
    records = [json.loads(line) for line in (out / "study.jsonl").read_text().splitlines()]
    assert len(records) == 56
    by_member = {}
    for r in records:
        by_member.setdefault(r["member"], []).append((r["seed"], r["name"]))
    assert len(by_member) == 28
    for member, seeds in by_member.items():
        assert sorted(seeds) == [(1, member), (2, member + "_s2")]
    csl = json.loads((out / "csl.json").read_text())
    assert len(csl["runs"]) == 28  # one per member, over its seeds
    assert all(len(run["seeds"]) == 2 for run in csl["runs"])
    report = (out / "report.md").read_text()
    assert "28 members, 2 seed(s) per member" in report
    # Run again: everything is found done, nothing is redone.
    again = subprocess.run(["bash", str(root / "scripts" / "study.sh"), "-np", "2", "-seeds", "2",
                            "-var", "particles", "12", "-var", "strain", "0.004", "-var",
                            "every", "100"], capture_output=True, text=True, timeout=900,
                           env=env)
    assert again.returncode == 0
    assert "samples 16/16 done" in again.stdout and "members 56/56 done" in again.stdout
    assert (out / "study.jsonl").read_text().count("\n") == 56
