"""The tables of docs/design-studies.md and docs/table7.md from the files
bench/thesis/run.sh writes: each study's measures with the two-port (the
shipped decks) and with the thesis's one-port (-D oneport=1) side by side.

Usage: /usr/bin/python3 bench/thesis/tables.py DIR [STUDY ...]
"""
import csv
import os
import subprocess
import sys

COUPLING = {"2": "two-port", "1": "one-port"}


def rows(path):
    """A CSV of msspice's as dicts of floats (the first table of a file with several)."""
    with open(path) as f:
        lines = []
        for line in f:
            if not line.strip():
                if lines:
                    break
                continue
            if not line.startswith("#"):
                lines.append(line)
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(lines)]


def evaluations(path):
    """The points an .optimize history holds (its lines after the header)."""
    with open(path) as f:
        return sum(1 for line in f if line.strip()) - 1


def sections(path):
    """A --doe file's tables by their comment line's first words."""
    out, name, lines = {}, None, []
    with open(path) as f:
        for line in f.read().split("\n") + [""]:
            if line.startswith("# "):
                name, lines = line[2:], []
            elif not line.strip():
                if name and lines:
                    out[name] = list(csv.DictReader(lines))
                name, lines = None, []
            else:
                lines.append(line)
    return out


def section(doe, start):
    return next(v for k, v in doe.items() if k.startswith(start))


def timing(d, name):
    path = os.path.join(d, name + ".time")
    if not os.path.exists(path):
        return ""
    wall, rss = open(path).read().split()[-2:]
    return "%.0f s, %.0f MB" % (float(wall), float(rss) / 1024)


def table(head, body):
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join("---:" if i else "---" for i in range(len(head))) + "|")
    for r in body:
        print("| " + " | ".join(r) + " |")
    print()


COSTS = ["cost1", "cost2", "cost3", "cost4"]


def taguchi(d):
    runs = {p: rows(os.path.join(d, "taguchi-%s.csv" % p)) for p in "21"}
    ref = {p: rows(os.path.join(d, "taguchi-ref-%s.csv" % p))[0] for p in "21"}
    print("### Taguchi L9: the reference design (Table 3)\n")
    table(["coupling", "f0 (Hz)", "f1 (Hz)", "SPL-bar (dB)", "STD (dB)", "time of the L9"],
          [[COUPLING[p], "%.1f" % ref[p]["f0"], "%.0f" % ref[p]["f1"], "%.2f" % ref[p]["spl_mean"],
            "%.3f" % ref[p]["spl_std"], timing(d, "taguchi-" + p)] for p in "21"])
    print("### Taguchi L9: the nine runs (two-port / one-port)\n")
    best = {p: {c: max(runs[p], key=lambda r: r[c])["run"] for c in COSTS} for p in "21"}
    body = []
    for a, b in zip(runs["2"], runs["1"]):
        cells = ["%d" % a["run"], "%.2f" % (a["hd"] * 1e3), "%.1f" % (a["hr"] * 1e3), "%.0f" % (a["dd"] * 1e3),
                 "%.0f" % (a["tt"] * 1e6)]
        cells += ["%.1f / %.1f" % (a["f0"], b["f0"]), "%.0f / %.0f" % (a["f1"], b["f1"]),
                  "%.2f / %.2f" % (a["spl_mean"], b["spl_mean"]), "%.3f / %.3f" % (a["spl_std"], b["spl_std"])]
        for c in COSTS:
            s = ["%.4f" % r[c] if r["run"] != best[p][c] else "**%.4f**" % r[c] for r, p in ((a, "2"), (b, "1"))]
            cells.append(" / ".join(s))
        body.append(cells)
    table(["run", "H", "h", "d", "t", "f0 (Hz)", "f1 (Hz)", "SPL-bar (dB)", "STD (dB)"] + COSTS, body)
    print("### Taguchi L9: the analysis\n")
    body = []
    for p in "21":
        doe = sections(os.path.join(d, "taguchi-doe-%s.csv" % p))
        pred = {r["response"]: r for r in section(doe, "the predicted optimum")}
        rank = section(doe, "factors ranked")
        for resp in COSTS + ["f0", "spl_std"]:
            r = pred[resp]
            order = sorted((x for x in rank if x["response"] == resp), key=lambda x: int(x["rank"]))
            unit = {"f0": " Hz", "spl_std": " dB"}.get(resp, "")
            fmt = "%.0f" if resp == "f0" else "%.2f" if resp == "spl_std" else "%.3f"
            body.append([COUPLING[p], resp, "%g" % (float(r["hd"]) * 1e3), "%g" % (float(r["hr"]) * 1e3),
                         "%g" % (float(r["dd"]) * 1e3), "%g" % (float(r["tt"]) * 1e6),
                         ", ".join(x["factor"] for x in order), (fmt % float(r["predicted"])) + unit,
                         (fmt % float(r["confirmed"])) + unit])
    table(["coupling", "response", "best H", "best h", "best d", "best t", "ranking", "predicted",
           "confirmation run"], body)


def table8(d):
    print("### Table 8: the vented box by SQP\n")
    body = []
    for name, label in (("lumped", "lumped"), ("2", "FEA two-port"), ("1", "FEA one-port")):
        r = rows(os.path.join(d, "table8-%s.csv" % name))
        hist = evaluations(os.path.join(d, "table8-hist-%s.csv" % name))
        for x, what in ((r[0], "original"), (r[-1], "optimum")):
            body.append([label + ", " + what, "%.3f" % (x["ap"] * 1e3), "%.2f" % (x["lp"] * 1e3),
                         "%.3f" % (x["vb"] * 1e6), "%.2f" % ((x["vb"] + 3.141592653589793 * x["ap"] ** 2 * x["lp"]) * 1e6),
                         "%.2f" % x["spl400"],
                         "%+.2f" % (x["spl400"] - r[0]["spl400"]) if what == "optimum" else "",
                         "%d" % hist if what == "optimum" else "",
                         timing(d, "table8-" + name) if what == "optimum" else ""])
    table(["", "a_P (mm)", "L_P (mm)", "V_AB (cm^3)", "V_AB + V_P (cm^3)", "SPL at 400 Hz (dB)", "gain (dB)",
           "evaluations", "time, peak RSS"], body)


def eq71(d):
    print("### Eq. 71 on the FEA model: CMA-ES, then SQP from its best; DIRECT beside them\n")
    body = []
    for p in "21":
        for phase, what in (("eq71-global", "CMA-ES"), ("eq71", "SQP from it"), ("eq71-direct", "DIRECT")):
            if not os.path.exists(os.path.join(d, "%s-%s.csv" % (phase, p))):
                continue   # a run the study did not make
            r = rows(os.path.join(d, "%s-%s.csv" % (phase, p)))
            hist = evaluations(os.path.join(d, "%s-hist-%s.csv" % (phase, p)))
            for x, label in ((r[0], "start"), (r[-1], what)):
                if label == "start" and phase != "eq71-global":
                    continue
                body.append([COUPLING[p] + ", " + label, "%.4f" % (x["hd"] * 1e3), "%.4f" % (x["hr"] * 1e3),
                             "%.4f" % (x["dd"] * 1e3), "%.3f" % (x["tt"] * 1e6), "%.1f" % x["f0"],
                             "%.2f" % x["spl_mean"], "%.3f" % x["spl_std"], "%.5f" % x["e71"],
                             "%d" % hist if label != "start" else "",
                             timing(d, "%s-%s" % (phase, p)) if label != "start" else ""])
    table(["", "H (mm)", "h (mm)", "d (mm)", "t (um)", "f0 (Hz)", "SPL-bar (dB)", "STD (dB)", "E",
           "evaluations", "time, peak RSS"], body)


def corrugation(d):
    runs = {p: rows(os.path.join(d, "corrugation-%s.csv" % p)) for p in "21"}
    print("### Table 7: corrugations (two-port / one-port)\n")
    body = []
    for a, b in zip(runs["2"], runs["1"]):
        body.append(["%d" % a["nc"]] + ["%s / %s" % (f % a[k], f % b[k]) for k, f in
                    (("f0", "%.1f"), ("f1", "%.0f"), ("spl_mean", "%.3f"), ("spl_std", "%.3f"), ("fz", "%.1f"))])
    table(["ncorr", "f0 (Hz)", "f1 (Hz)", "SPL-bar (dB)", "STD (dB)", "fz (Hz)"], body)
    body = []
    for a, b in zip(runs["2"][1:], runs["1"][1:]):
        body.append(["%d" % a["nc"]] + ["%.4f / %.4f" % (a[c], b[c]) for c in COSTS])
    table(["ncorr"] + ["scheme %d" % (i + 1) for i in range(4)], body)
    print("Time: two-port %s, one-port %s (its FEA from the cache).\n"
          % (timing(d, "corrugation-2"), timing(d, "corrugation-1")))


def fea_pareto(d):
    print("### Eq. 63's front on the FEA model\n")
    print("Time: %s.\n" % timing(d, "fea-pareto"))
    sys.stdout.flush()
    subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "front63.py"),
                    os.path.join(d, "fea-pareto-all.csv"), os.path.join(d, "fea-pareto-front.csv"),
                    os.path.join(d, "fea-pareto-placed.csv")], check=True)


if __name__ == "__main__":
    d = sys.argv[1]
    for s in sys.argv[2:] or ["taguchi", "table8", "eq71", "fea-pareto", "corrugation"]:
        globals()[s.replace("-", "_")](d)
