"""Which signals keep the doublet's loops iterating (issue 13): per phase, the iterations per
window of the aeroelastic and interface loops, the interface iterations by aeroelastic iteration,
and for each loop's first, second and third iteration the windows where it did not converge, by
how much (the largest change over its tolerance, atol + rtol*|x|) and on which signals.

    python tests/benchmarks/doublet_convergence.py LOG.jsonl [bench_ic3x_doublet options]
    python tests/benchmarks/doublet_convergence.py LOG.jsonl --report-only [--shift]

Runs :mod:`tests.benchmarks.bench_ic3x_doublet` with every accelerator's ``next`` wrapped (from
outside: it is called once per iteration that did not converge, with the iterate and its
result), writes one JSON line per group window and prints the report. Not a test: counts only,
no timing.
"""
from __future__ import annotations

import collections
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from hsv_cosim.master import coupling  # noqa: E402

#: phases of the doublet (s): before it, the doublet and its ringing, after; the shifted run's
PHASES = [(0.0, 0.5), (0.5, 1.1), (1.1, 2.0)]
SHIFTED = [(0.0, 0.05), (0.05, 0.3)]


def record(log: list):
    """Wrap the implicit window so that each of its windows appends ``{g, t, n, its}`` to
    ``log``: ``its`` per iteration that did not converge, its worst change over tolerance, how
    many signals failed and the eight worst (name, ratio)."""
    run = coupling._ImplicitWindow._iterate

    def _iterate(self, t, h, holder, snap, retry):
        acc = self.engine.acc[self.group.name]
        names = [".".join(self.engine.signals[k]) for k in self.C]
        rec = {"g": self.group.name, "t": round(t, 9), "its": []}
        plain = acc.next

        def next_(x, gx):
            q = np.abs(gx - x) / (self.atol + self.rtol * np.abs(gx))
            bad = np.flatnonzero(q > 1.0)
            bad = bad[np.argsort(-q[bad])]
            rec["its"].append({"worst": float(q.max()), "nbad": int(bad.size),
                               "bad": [(names[k], float(q[k])) for k in bad[:8]]})
            return plain(x, gx)
        acc.next = next_
        try:
            run(self, t, h, holder, snap, retry)
        finally:
            del acc.next
        rec["n"] = len(rec["its"]) + 1
        log.append(rec)
    coupling._ImplicitWindow._iterate = _iterate


def report(recs: list, phases, outer="aeroelastic", inner="interface"):
    windows = collections.defaultdict(lambda: {"inner": [], "outer": None})
    for r in recs:
        w = windows[r["t"]]
        if r["g"] == inner:
            w["inner"].append(r)
        else:
            w["outer"] = r
    for a, b in phases:
        ws = [w for t, w in windows.items() if a <= t < b and w["outer"]]
        if not ws:
            continue
        print(f"{a:g}-{b:g} s: {len(ws)} windows, {outer} "
              f"{np.mean([w['outer']['n'] for w in ws]):.2f}, {inner} "
              f"{np.mean([sum(i['n'] for i in w['inner']) for w in ws]):.2f} per window")
        per_k = collections.defaultdict(list)
        for w in ws:
            for k, i in enumerate(w["inner"]):
                per_k[k].append(i["n"])
        print(f"  {inner} iterations in {outer} iteration k: " + ", ".join(
            f"k={k + 1} {np.mean(v):.2f} ({len(v)} windows)" for k, v in sorted(per_k.items())))
        for label, pick in ((outer, lambda w: [w["outer"]]), (inner, lambda w: w["inner"])):
            for it in range(3):
                runs = [r["its"][it] for w in ws for r in pick(w) if len(r["its"]) > it]
                if not runs:
                    continue
                top = collections.Counter(n.split("[")[0] for r in runs for n, _ in r["bad"][:3])
                worst = [r["worst"] for r in runs]
                print(f"  {label} iteration {it + 1} not converged in {len(runs)} windows: "
                      f"change/tolerance median {np.median(worst):.3g}, largest "
                      f"{max(worst):.3g}; most often worst: {top.most_common(5)}")


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    out = Path(argv.pop(0))
    phases = SHIFTED if "--shift" in argv else PHASES
    if "--report-only" not in argv:
        from tests.benchmarks import bench_ic3x_doublet
        log: list = []
        record(log)
        try:
            bench_ic3x_doublet.main(argv)
        finally:
            out.write_text("\n".join(json.dumps(r) for r in log))
    report([json.loads(line) for line in out.read_text().splitlines()], phases)


if __name__ == "__main__":
    sys.exit(main())
