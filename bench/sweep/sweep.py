#!/usr/bin/env python3
"""The mesher's robustness sweep: random parts x resolutions, one JSON line per case, a summary.

Driven by bench/sweep.sh (see bench/README.md); can be run alone:

    python3 bench/sweep/sweep.py run --parts DIR --cells 12,20,32,48 -j 2 --results R.jsonl
    python3 bench/sweep/sweep.py summary R.jsonl        (Markdown tables)

Per case it runs `hexsmooth mesh PART --cells C -o WORK/PART-C.vtk -q [--json]` (with --json only
where `hexsmooth mesh --help` offers it: whatever that prints as JSON is kept under "mesh_json" and
its known keys, `constraint_releases` among them, copied up), reads hexes, Js before and after and
the phase times from the text, then `hexsmooth quality OUT.vtk --json --threshold 0.2` for the
figures of the result. A failing case (exit not 0, inverted hexes, or min Js < 0.2) gets its worst
hexes classified by feature (bench/sweep/classify.py) with --classify. Meshes are deleted unless
--keep. Standard library only.
"""

import argparse
import concurrent.futures as cf
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

COPY_KEYS = ("constraint_releases", "released", "grid_placement", "refinement", "hexes", "min_js",
             "mean_js", "inverted")


def mesh_supports_json(exe):
    try:
        out = subprocess.run([exe, "mesh", "--help"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return False
    return re.search(r"^\s+--json\b", out.stdout, re.M) is not None  # an option, not the footer


def parse_mesh_text(text):
    r = {}
    m = re.search(r"grid (\d+)x(\d+)x(\d+), cell ([0-9.eE+-]+), (\d+) cells kept \(\+(\d+) for", text)
    if m:
        r["grid"] = [int(m.group(1)), int(m.group(2)), int(m.group(3))]
        r["cell"] = float(m.group(4))
        r["kept_cells"], r["manifold_fixes"] = int(m.group(5)), int(m.group(6))
    m = re.search(r"(\d+) hexes \((\d+) in the pillow layer\), (\d+) nodes: (\d+) volume, (\d+) "
                  r"surface, (\d+) curve, (\d+) vertex; (\d+) curves, (\d+) vertices, (\d+) surfaces",
                  text)
    if m:
        g = [int(x) for x in m.groups()]
        r.update(pillow_hexes=g[1], curve_nodes=g[5], vertex_nodes=g[6], curves=g[7],
                 vertices=g[8], surfaces=g[9])
    m = re.search(r"min scaled Jacobian\s+(\S+)\s+(\S+)", text)
    if m:
        r["min_js_before"] = float(m.group(1))
    m = re.search(r"inverted \(<= 0\)\s+(\d+)\s+(\d+)", text)
    if m:
        r["inverted_before"] = int(m.group(1))
    phases = {}
    for m in re.finditer(r"^(geometry|generate|setup|[a-z()-]*laplace|optimize[a-z()]*|write)\s+"
                         r"(?:(\d+)\s+(\d+)\s+)?([0-9.]+)$", text, re.M):
        phases[m.group(1)] = float(m.group(4))
    if phases:
        r["phases_s"] = phases
    return r


def json_objects(text):
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("{") and line.endswith("}"):
            try:
                out.append(json.loads(line))
            except ValueError:
                pass
    return out


def run_case(exe, part, cells, work, backend, timeout, use_json, classify, keep):
    name = os.path.splitext(os.path.basename(part))[0]
    out = os.path.join(work, "%s-c%d.vtk" % (name, cells))
    rec = {"part": name, "cells": cells}
    try:
        with open(part) as f:
            desc = json.load(f).get("description", "")
        m = re.match(r"recipe (\w+); ([\w-]+)", desc)
        if m:
            rec["recipe"], rec["orientation"] = m.group(1), m.group(2)
    except (OSError, ValueError):
        pass
    cmd = [exe, "mesh", part, "--cells", str(cells), "--backend", backend, "-q", "-o", out]
    if use_json:
        cmd.append("--json")
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        rec["exit"] = p.returncode
        stdout, stderr = p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rec["exit"] = "timeout"
        stdout = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        stderr = ""
    rec["time_s"] = round(time.monotonic() - t0, 3)
    rec.update(parse_mesh_text(stdout))
    objs = json_objects(stdout)
    if objs:
        rec["mesh_json"] = objs[-1]
        for k in COPY_KEYS:
            if k in objs[-1] and k not in ("hexes", "min_js", "mean_js", "inverted"):
                rec[k] = objs[-1][k]
    if not measured(rec):
        rec["error"] = (stderr.strip().splitlines() or [""])[-1][:300]
    if measured(rec) and os.path.exists(out):
        q = subprocess.run([exe, "quality", out, "--json", "--threshold", "0.2"],
                           capture_output=True, text=True, timeout=timeout)
        if q.returncode == 0:
            s = json.loads(q.stdout)
            rec.update(hexes=s["hexes"], nodes=s["nodes"], min_js=round(s["min_js"], 6),
                       mean_js=round(s["mean_js"], 6), inverted=s["inverted"],
                       below_0_2=s["below_threshold"])
        else:
            rec["error"] = "quality: " + q.stderr.strip()[:200]
    rec["ok"] = (measured(rec) and rec.get("inverted") == 0 and rec.get("min_js", -1) >= 0.2)
    if classify and not rec["ok"] and measured(rec) and "cell" in rec:
        import classify as cl
        try:
            c = cl.classify_mesh(part, out, rec["cell"], pillow=rec.get("pillow_hexes"))
            rec["where"] = {k: c[k] for k in ("class", "majority", "counts", "also", "looked_at",
                                               "collapsed", "folded", "in_pillow",
                                               "worst_corner_on_boundary",
                                               "quad_on_two_surfaces")}
            rec["where"]["worst"] = c["worst"][:3]
        except Exception as e:  # a classification problem must not lose the case
            rec["where"] = {"error": repr(e)[:200]}
    if not keep and os.path.exists(out):
        os.remove(out)
    return rec


def cmd_run(a):
    parts = sorted((os.path.join(a.parts, f) for f in os.listdir(a.parts) if f.endswith(".json")),
                   key=lambda p: [int(x) if x.isdigit() else x
                                  for x in re.split(r"(\d+)", os.path.basename(p))])
    cells = [int(c) for c in a.cells.split(",")]
    cases = [(p, c) for c in cells for p in parts]
    if a.failing_in:  # only the cases that failed in an earlier run (to look at them again)
        failed = {(r["part"], r["cells"]) for r in load(a.failing_in) if not r.get("ok")}
        cases = [(p, c) for p, c in cases
                 if (os.path.splitext(os.path.basename(p))[0], c) in failed]
    os.makedirs(a.work, exist_ok=True)
    use_json = mesh_supports_json(a.exe)
    print("sweep: %d parts x cells %s: %d cases, %d jobs, mesh --json %s" % (
        len(parts), cells, len(cases), a.jobs, "yes" if use_json else "not offered"),
        file=sys.stderr)
    done = 0
    with open(a.results, "w") as out, cf.ThreadPoolExecutor(a.jobs) as pool:
        futs = [pool.submit(run_case, a.exe, p, c, a.work, a.backend, a.timeout, use_json,
                            a.classify, a.keep) for p, c in cases]
        for fut in cf.as_completed(futs):
            rec = fut.result()
            out.write(json.dumps(rec, sort_keys=True) + "\n")
            out.flush()
            done += 1
            if done % 20 == 0 or done == len(cases):
                print("sweep: %d/%d cases" % (done, len(cases)), file=sys.stderr)
    return 0


def load(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def pct(n, d):
    return "%5.1f%%" % (100.0 * n / d) if d else "  -  "


def measured(r):
    """The run wrote its mesh: exit 0, or 3 (hexsmooth mesh: written, but below the quality bar)."""
    return r.get("exit") in (0, 3)


def badness(r):
    """Sort key, worst first: failed runs, then by min Js, then by inverted count."""
    if not measured(r):
        return (0, 0.0, 0)
    return (1, r.get("min_js", -2), -r.get("inverted", 0))


def summarize(recs):
    lines = []
    n = len(recs)
    ok_exit = [r for r in recs if measured(r)]
    zero_inv = [r for r in ok_exit if r.get("inverted") == 0]
    ge2 = [r for r in ok_exit if r.get("inverted") == 0 and r.get("min_js", -1) >= 0.2]
    ge3 = [r for r in ok_exit if r.get("inverted") == 0 and r.get("min_js", -1) >= 0.3]
    lines.append("cases %d: exit 0 %s, 0 inverted %s, min Js >= 0.2 %s, min Js >= 0.3 %s" % (
        n, pct(len(ok_exit), n), pct(len(zero_inv), n), pct(len(ge2), n), pct(len(ge3), n)))
    placed = {}
    for r in recs:
        placed[r.get("grid_placement", 1)] = placed.get(r.get("grid_placement", 1), 0) + 1
    if set(placed) != {1}:
        lines.append("grid placement of the mesh kept (1: the centred grid): " + ", ".join(
            "%d: %d cases" % (k, placed[k]) for k in sorted(placed)))
    refined = {}
    for r in recs:
        refined[r.get("refinement", 0)] = refined.get(r.get("refinement", 0), 0) + 1
    if set(refined) != {0}:
        lines.append("finer grid of the mesh kept (0: the cell asked; 1-4: 1.25x-2x finer): " +
                     ", ".join("%d: %d cases" % (k, refined[k]) for k in sorted(refined)))

    def table(key, label):
        groups = {}
        for r in recs:
            groups.setdefault(r.get(key), []).append(r)
        rows = ["| %s | cases | 0 inverted | min Js >= 0.2 | min Js >= 0.3 | median time |" % label,
                "|---|---|---|---|---|---|"]
        for g in sorted(groups, key=lambda x: (str(type(x)), x)):
            rs = groups[g]
            t = sorted(r.get("time_s", 0) for r in rs)
            rows.append("| %s | %d | %s | %s | %s | %.2f s |" % (
                g, len(rs), pct(sum(r.get("inverted") == 0 and measured(r) for r in rs),
                                len(rs)),
                pct(sum(measured(r) and r.get("inverted") == 0 and
                        r.get("min_js", -1) >= 0.2 for r in rs), len(rs)),
                pct(sum(measured(r) and r.get("inverted") == 0 and
                        r.get("min_js", -1) >= 0.3 for r in rs), len(rs)),
                t[len(t) // 2]))
        return rows

    lines += [""] + table("cells", "cells") + [""] + table("orientation", "orientation")
    lines += [""] + table("recipe", "recipe")
    fails = sorted((r for r in recs if not (measured(r) and r.get("inverted") == 0 and
                                            r.get("min_js", -1) >= 0.2)), key=badness)
    classes = {}
    for r in fails:
        c = (r.get("where") or {}).get("class") or ("exit %s" % r.get("exit")
                                                    if not measured(r) else "unclassified")
        classes.setdefault(c, []).append(r)
    lines += ["", "failing cases by the class of their worst hex:", "",
              "| class | cases | at 12 / 20 / 32 / 48 cells |", "|---|---|---|"]
    for c in sorted(classes, key=lambda c: -len(classes[c])):
        by = [sum(r["cells"] == k for r in classes[c]) for k in (12, 20, 32, 48)]
        lines.append("| %s | %d | %s |" % (c, len(classes[c]), " / ".join(map(str, by))))
    tags = {}
    for r in fails:
        w = r.get("where") or {}
        seen = set(w.get("counts", {})) | set(w.get("also", {}))
        if w.get("collapsed"):
            seen.add("a collapsed hex (shortest edge < 0.1 cell)")
        if w.get("folded"):
            seen.add("a folded boundary quad (outer face against grad phi)")
        if w.get("in_pillow"):
            seen.add("a pillow hex")
        if w.get("quad_on_two_surfaces"):
            seen.add("a pillow hex whose boundary quad spans two surfaces")
        if w.get("worst_corner_on_boundary"):
            seen.add("a pillow hex whose worst corner is a boundary node")
        for t in seen:
            tags.setdefault(t, []).append(r)
    lines += ["", "failing cases with the feature anywhere among their worst hexes (up to 40 "
              "below 0.2 looked at):", "", "| feature | cases | at 12 / 20 / 32 / 48 cells |",
              "|---|---|---|"]
    for t in sorted(tags, key=lambda t: -len(tags[t])):
        by = [sum(r["cells"] == k for r in tags[t]) for k in (12, 20, 32, 48)]
        lines.append("| %s | %d | %s |" % (t, len(tags[t]), " / ".join(map(str, by))))
    lines += ["", "failing cases, worst first (%d):" % len(fails), ""]
    lines.append("| part | recipe | cells | exit | hexes | min Js | inverted | < 0.2 | worst hex at |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for r in fails:
        w = r.get("where") or {}
        at = w.get("class", r.get("error", "-"))
        surfaces = w.get("worst_surfaces") or (w.get("worst") or [{}])[0].get("surfaces")
        if surfaces:
            at += " (%s)" % ", ".join(surfaces[:3])
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["part"], r.get("recipe", "-"), r["cells"], r.get("exit"), r.get("hexes", "-"),
            "%.3f" % r["min_js"] if "min_js" in r else "-", r.get("inverted", "-"),
            r.get("below_0_2", "-"), at))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--parts", required=True, help="folder of part-*.json")
    r.add_argument("--cells", default="12,20,32,48")
    r.add_argument("-j", "--jobs", type=int, default=2)
    r.add_argument("--results", required=True, help="JSON lines, one per case")
    r.add_argument("--exe", default="build/hexsmooth")
    r.add_argument("--backend", default="reference")
    r.add_argument("--work", default="/tmp/hexsmooth-sweep-work")
    r.add_argument("--timeout", type=float, default=600)
    r.add_argument("--classify", action="store_true", help="classify the worst hexes of failures")
    r.add_argument("--keep", action="store_true", help="keep the meshes in --work")
    r.add_argument("--failing-in", metavar="RESULTS",
                   help="run only the cases that failed in these earlier results")
    s = sub.add_parser("summary")
    s.add_argument("results")
    a = ap.parse_args()
    if a.cmd == "run":
        return cmd_run(a)
    print(summarize(load(a.results)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
