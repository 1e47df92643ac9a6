#!/usr/bin/env python3
"""compare.py RUN_A RUN_B: every output of two tutorial runs, step by step.

Text files must be byte-identical (HResults' Date line and paths aside);
MMFs are compared macro by macro (HTK writes models in hash-table order),
numbers within a relative tolerance (default 1e-5, --tol).  Binary MMFs are
first written as text by the HHEd first on PATH (HHEd -w with an empty
edit script).  Prints one line per file and exits 1 when any differ."""
import os, re, subprocess, sys, tempfile

TEXT = ["wdnet", "dict", "monophones1", "monophones0", "dlog", "words.mlf", "testref.mlf",
        "phones0.mlf", "phones1.mlf", "aligned.mlf", "wintri.mlf", "triphones1",
        "mktri.hed", "fulllist0", "dict-tri", "flog", "fulllist", "tree.hed", "trees",
        "tiedlist", "recout.mlf", "logs/hhed_tree.log", "logs/hresults.log"]
FLOOR = 0.01
HMMS = ["hmm0/proto", "hmm0/vFloors"] + [f"hmm{i}" for i in range(1, 16) if i != 4]


def read_text(path):
    with open(path, errors="replace") as f:
        return [l for l in f if not l.lstrip().startswith("Date:")]


def to_text(run, d, tmp):
    """The MMFs of directory d as one text MMF (converted when binary)."""
    files = [os.path.join(run, d, f) for f in ("macros", "hmmdefs")]
    if all(b"<BEGINHMM>" in open(f, "rb").read() or b"~o" in open(f, "rb").read()[:3] and
           b"\0" not in open(f, "rb").read() for f in files):
        return "".join(open(f).read() for f in files)
    lst = os.path.join(run, "tiedlist" if d in ("hmm13", "hmm14", "hmm15") else
                       "triphones1" if d in ("hmm10", "hmm11", "hmm12") else "monophones1")
    empty, out = os.path.join(tmp, "empty.hed"), os.path.join(tmp, "out.mmf")
    open(empty, "w").close()
    subprocess.run(["HHEd", "-H", files[0], "-H", files[1], "-w", out, empty, lst],
                   check=True, capture_output=True)
    return open(out).read()


def macros(text):
    """{(type, name): [tokens]} for each macro of a text MMF."""
    out, key = {}, ("~o", "")
    for tok in re.findall(r'~[a-z] "[^"]*"|\S+', text):
        if tok.startswith("~") and " " in tok:
            key = (tok[:2], tok[4:-1]); out[key] = []
        elif tok == "~o":
            key = ("~o", ""); out[key] = []
        else:
            out.setdefault(key, []).append(tok)
    return out


def same_tokens(a, b, tol):
    """Relative differences of values of magnitude >= FLOOR (smaller ones, the
    means of delta coefficients near 0, lose digits to cancellation in the
    float accumulators HTK uses) and absolute ones below it."""
    if len(a) != len(b):
        return False, float("inf"), float("inf")
    worst, worst_abs = 0.0, 0.0
    for x, y in zip(a, b):
        if x == y:
            continue
        try:
            fx, fy = float(x), float(y)
        except ValueError:
            return False, float("inf"), float("inf")
        scale = max(abs(fx), abs(fy))
        if scale >= FLOOR:
            worst = max(worst, abs(fx - fy) / scale)
        else:
            worst_abs = max(worst_abs, abs(fx - fy))
    return worst <= tol and worst_abs <= tol * FLOOR, worst, worst_abs


def compare_mmf(ta, tb, tol):
    ma, mb = macros(ta), macros(tb)
    if set(ma) != set(mb):
        return False, f"macro sets differ ({len(ma)} vs {len(mb)})"
    worst, worst_abs, bad = 0.0, 0.0, 0
    for k in ma:
        ok, w, wa = same_tokens(ma[k], mb[k], tol)
        worst, worst_abs, bad = max(worst, w), max(worst_abs, wa), bad + (not ok)
    return bad == 0, (f"{len(ma)} macros, {bad} beyond tolerance, max rel diff {worst:.1e}"
                      f" (|x| >= {FLOOR}), max abs diff {worst_abs:.1e} (|x| < {FLOOR})")


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--tol")]
    tol = float(next((a.split("=")[1] for a in sys.argv[1:] if a.startswith("--tol=")), 1e-5))
    a, b = args
    failed = 0
    for f in TEXT:
        pa, pb = os.path.join(a, f), os.path.join(b, f)
        if not os.path.exists(pa) or not os.path.exists(pb):
            print(f"MISSING   {f}"); failed += 1; continue
        la, lb = read_text(pa), read_text(pb)
        same = [l.replace(a, "") for l in la] == [l.replace(b, "") for l in lb]
        print(f"{'identical' if same else 'DIFFER   '} {f}")
        failed += not same
    with tempfile.TemporaryDirectory() as tmp:
        for d in HMMS:
            if "/" in d:
                ok, what = compare_mmf(open(os.path.join(a, d)).read(),
                                       open(os.path.join(b, d)).read(), tol)
            else:
                raw = all(open(os.path.join(a, d, f), "rb").read() == open(os.path.join(b, d, f), "rb").read()
                          for f in ("macros", "hmmdefs"))
                ok, what = compare_mmf(to_text(a, d, tmp), to_text(b, d, tmp), tol)
                what = ("byte-identical; " if raw else "") + what
            print(f"{'same     ' if ok else 'DIFFER   '} {d}: {what}")
            failed += not ok
    sys.exit(1 if failed else 0)


main()
