"""The msspice module against msspice run --digits 17 (exact doubles):
test_msspice.py MSSPICE TMPDIR. Every check prints its line; exit 1 on
the first failure."""
import csv, math, os, subprocess, sys, threading
import numpy as np
import msspice

exe, tmp = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
oom = os.path.join(here, "..", "oom")


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def reference(deck, defs=()):
    """msspice run's sweep and measures: (header, rows) of each, as floats."""
    args = [exe, "run", deck, "--digits", "17", "-o", tmp + "/r.csv", "--meas", tmp + "/m.csv"]
    for k, v in defs:
        args += ["-D", "%s=%r" % (k, v)]
    subprocess.run(args, stderr=subprocess.DEVNULL, check=False)
    out = []
    for p in ("/r.csv", "/m.csv"):
        with open(tmp + p) as f:
            rows = [r for r in csv.reader(f) if r]
        out.append((rows[0] if rows else [], [[float(x) if x not in ("", '""') else math.nan for x in r] for r in rows[1:]]))
    return out


def same(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def check(deck, **over):
    (hdr, rows), (mh, mrows) = reference(deck, over.items())
    res = msspice.Deck(deck).run(**over)
    npar = len(res.param_names)
    if hdr[:npar] != res.param_names or hdr[npar] != "freq" or hdr[npar + 1:] != res.columns:
        fail("%s: names %s vs %s" % (deck, hdr, res.param_names + ["freq"] + res.columns))
    at = 0
    for v in range(res.variants):
        f = res.freq(v)
        block = np.array(rows[at:at + len(f)])
        at += len(f)
        if not same(block[:, npar], f):
            fail("%s: variant %d: freq" % (deck, v))
        for j, c in enumerate(res.columns):
            col = res.column(c, variant=v)
            if not isinstance(col, np.ndarray) or not same(block[:, npar + 1 + j], col):
                fail("%s: variant %d: %s" % (deck, v, c))
        if npar and not same(block[0, :npar], list(res.params(v).values())):
            fail("%s: variant %d: params" % (deck, v))
        m = res.measures(v)
        if list(m) != mh[npar:] or (m and not same(mrows[v][npar:], list(m.values()))):
            fail("%s: variant %d: measures %s vs %s" % (deck, v, m, mrows[v]))
    if at != len(rows):
        fail("%s: %d rows, the module %d" % (deck, len(rows), at))
    if not same(res[res.columns[0]], res.column(res.columns[0], variant=0)):
        fail("result[name] is not variant 0's column")
    print("same doubles: %s %s (%d variants, %d columns, %d measures)" % (
        deck, over or "", res.variants, len(res.columns), len(res.measure_names)))
    return res


check("netlists/closed-box-step.cir")
check("netlists/closed-box-step.cir", mms=1.5e-4, RE=6.5)
check("tests/meas/003-two-peaks.cir")
check(os.path.join(oom, "fea.cir"))
check("netlists/microspeaker-vented-opt.cir")     # .optimize: its start and optimum
check("netlists/closed-box-pareto.cir")           # pagmo's NSGA-II: the library opens msspice-pagmo.so of its prefix
check("netlists/microspeaker-taguchi.cir")        # .doe: its runs, FEA

# from_text: the same numbers as the file, the name in the messages
text = open("netlists/closed-box-step.cir").read()
a = msspice.Deck.from_text(text, name="netlists/closed-box-step.cir").run()
b = msspice.Deck("netlists/closed-box-step.cir").run()
if not all(same(a.column(c, variant=v), b.column(c, variant=v)) for v in range(3) for c in a.columns):
    fail("from_text differs from the file")
if "netlists/closed-box-step.cir:49:9: note:" not in a.diagnostics:
    fail("from_text: the diagnostics do not name the file")
print("from_text: same doubles, its name in the diagnostics")

# errors carry msspice run's messages
bad = "bad\nR1 1 0 {1/0}\nV1 1 0 AC 1\n.ac dec 2 1 10\n.end\n"
with open(tmp + "/bad.cir", "w") as f:
    f.write(bad)
ref = subprocess.run([exe, "run", tmp + "/bad.cir"], capture_output=True, text=True).stderr
try:
    msspice.Deck.from_text(bad, name=tmp + "/bad.cir")
    fail("a bad deck did not raise")
except msspice.Error as e:
    if e.diagnostics != ref or e.status != msspice.STATUS["input"] or "error:" not in str(e):
        fail("bad deck: %r vs %r" % (e.diagnostics, ref))
try:
    msspice.Deck(tmp + "/missing.cir")
    fail("a missing deck did not raise")
except msspice.Error as e:
    if e.status != msspice.STATUS["io"] or "cannot open" not in e.diagnostics:
        fail("missing deck: %s" % e)
try:
    msspice.Deck("netlists/closed-box-step.cir").run(nosuch=1)
    fail("an unknown override did not raise")
except msspice.Error as e:
    if "no top-level .param 'nosuch'" not in e.diagnostics:
        fail("unknown override: %s" % e)
print("errors: msspice.Error with the diagnostics and the status")

# two threads on one deck: the same doubles as one
deck = msspice.Deck(os.path.join(oom, "vented.cir"))
one = deck.run()
got = [None, None]
def job(i):
    got[i] = deck.run()
ts = [threading.Thread(target=job, args=(i,)) for i in range(2)]
[t.start() for t in ts]
[t.join() for t in ts]
for g in got:
    if not all(same(g[c], one[c]) for c in one.columns):
        fail("threads differ")
print("two threads on one deck: the same doubles")
for name in ("Deck", "Result", "Error"):
    if len((getattr(msspice, name).__doc__ or "").split()) < 20:
        fail("%s has no docstring" % name)
print("pass")
