#!/usr/bin/env python3
"""Sanity checks on e212_polars.csv (made by polars.py).  Standard library only.

    python3 check_polars.py [e212_polars.csv] [--nf-xfoil e212_polars_nfgrid.csv]

Asserts:
  * the CSV has the commented header and columns re,alpha_deg,cl,cd,cm,filled;
  * every (Re, alpha) of the grid given in the header is present exactly once, sorted by Re
    then alpha, all values finite, filled in {0, 1, 2};
  * cd > 0 everywhere;
  * cl rises with alpha over -4..6 deg at every Re (strictly, point to point);
  * the grid spans stall: at every Re the measured CLmax is not at the grid's upper end and
    cl has a local minimum below 0 deg that is not at the grid's lower end;
  * CLmax grows with Re (roughly: each Re's CLmax >= the previous Re's minus 0.02, and the
    last Re's > the first's);
  * CDmin falls with Re (roughly: each Re's <= the previous Re's * 1.05, last < first).
Reports (not asserted): CLmax / CDmin per Re, and a comparison with NeuralFoil 0.3.3 at Re
1e5, 3e5, 1e6 from ../shared/reference/bem/e212/e212_neuralfoil_0.3.3.csv, (a) with
XFOIL run by polars.py at exactly those Re on NeuralFoil's grid (-10..20 deg step 0.5), if
--nf-xfoil names that CSV, and (b) with this table interpolated linearly in log10(Re).
Prints the file's sha256 and the sha256 of its data part (everything but the # lines).
"""

import argparse
import bisect
import csv
import hashlib
import io
import math
import os
import sys

# the shared reference folder sits beside the repository (../shared from its root)
NF_CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                      "shared", "reference", "bem", "e212", "e212_neuralfoil_0.3.3.csv")
NF_RE = (1e5, 3e5, 1e6)


def load(path):
    with open(path, "rb") as f:
        raw = f.read()
    text = raw.decode("ascii")
    header = [ln for ln in text.splitlines() if ln.startswith("#")]
    body = "".join(ln + "\n" for ln in text.splitlines() if not ln.startswith("#"))
    rows = list(csv.DictReader(io.StringIO(body)))
    return raw, header, body, rows


def table(rows):
    """{re: {alpha: (cl, cd, cm, filled)}}"""
    t = {}
    for r in rows:
        t.setdefault(float(r["re"]), {})[float(r["alpha_deg"])] = (
            float(r["cl"]), float(r["cd"]), float(r["cm"]), int(r["filled"]))
    return t


def clmax_cdmin(pol, lo=None, hi=None):
    """pol: {alpha: (cl, cd, ...)}; over lo <= alpha <= hi if given."""
    pts = [(a, v) for a, v in sorted(pol.items())
           if (lo is None or a >= lo - 1e-9) and (hi is None or a <= hi + 1e-9)]
    a_cl, v_cl = max(pts, key=lambda p: p[1][0])
    a_cd, v_cd = min(pts, key=lambda p: p[1][1])
    return v_cl[0], a_cl, v_cd[1], a_cd


def interp_logre(t, res, re_q):
    """Table at re_q, linear in log10(Re) between the bracketing rows, on their alphas."""
    k = bisect.bisect_left(res, re_q)
    lo, hi = res[k - 1], res[k]
    w = (math.log10(re_q) - math.log10(lo)) / (math.log10(hi) - math.log10(lo))
    return {a: tuple((1 - w) * t[lo][a][j] + w * t[hi][a][j] for j in range(3))
            for a in t[lo]}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="?", default=os.path.join(here, "e212_polars.csv"))
    ap.add_argument("--nf-xfoil", default=os.path.join(here, "e212_polars_nfgrid.csv"),
                    help="XFOIL at Re 1e5, 3e5, 1e6 on alpha -10..20 step 0.5 (polars.py "
                         "--re=1e5,3e5,1e6 --alpha=-10:20:0.5 --out=...)")
    args = ap.parse_args()

    raw, header, body, rows = load(args.csv)
    failures = []

    def check(cond, msg):
        print(("PASS  " if cond else "FAIL  ") + msg)
        if not cond:
            failures.append(msg)

    # --- structure -------------------------------------------------------------------------
    check(len(header) > 10, f"commented header present ({len(header)} lines)")
    cols = body.splitlines()[0].split(",")
    check(cols == ["re", "alpha_deg", "cl", "cd", "cm", "filled"], f"columns {cols}")
    hre = next(h for h in header if h.startswith("# Re list:"))
    re_list = [float(x) for x in hre.split(":", 1)[1].split("(")[0].split(",")]
    hal = next(h for h in header if h.startswith("# alpha grid:"))
    w = hal.split(":", 1)[1].split()
    amin, amax, step = float(w[0]), float(w[2]), float(w[5])
    n_al = int(round((amax - amin) / step)) + 1
    alphas = [round(amin + i * step, 6) + 0.0 for i in range(n_al)]
    print(f"      grid from header: {len(re_list)} Re x {len(alphas)} alpha "
          f"({amin:g}..{amax:g} step {step:g})")
    keys = [(float(r["re"]), float(r["alpha_deg"])) for r in rows]
    expected = [(r, a) for r in re_list for a in alphas]
    check(keys == expected, f"every grid point present once, sorted by Re then alpha "
                            f"({len(keys)} rows, {len(expected)} expected)")
    finite = all(math.isfinite(float(r[c])) for r in rows for c in ("cl", "cd", "cm"))
    check(finite, "all cl, cd, cm finite")
    check(all(r["filled"] in ("0", "1", "2") for r in rows), "filled in {0,1,2}")
    t = table(rows)

    # --- physics ---------------------------------------------------------------------------
    check(all(v[1] > 0 for pol in t.values() for v in pol.values()), "cd > 0 everywhere")
    lin = [a for a in alphas if -4 - 1e-9 <= a <= 6 + 1e-9]
    bad = [(r, a) for r in re_list for a0, a in zip(lin, lin[1:]) if t[r][a][0] <= t[r][a0][0]]
    check(not bad, f"cl rises with alpha over {lin[0]:g}..{lin[-1]:g} deg at every Re"
                   + (f" (fails at {bad})" if bad else ""))

    print("\n      Re          CLmax  @alpha  CDmin    @alpha  neg.stall  filled(0/1/2)")
    stats = {}
    for r in re_list:
        meas = {a: v for a, v in t[r].items() if v[3] == 0}
        clmax, a_cl, cdmin, a_cd = clmax_cdmin(meas)
        down = [(a, meas[a][0]) for a in sorted(meas, reverse=True) if a <= 0]
        a_neg = next((down[k][0] for k in range(1, len(down) - 1)
                      if down[k][1] < down[k - 1][1] and down[k][1] <= down[k + 1][1]), None)
        nf = [sum(1 for v in t[r].values() if v[3] == f) for f in (0, 1, 2)]
        stats[r] = (clmax, a_cl, cdmin, a_cd, a_neg)
        print(f"      {r:<10.4g} {clmax:7.4f} {a_cl:6.1f}  {cdmin:.5f} {a_cd:6.1f}  "
              f"{'-' if a_neg is None else f'{a_neg:6.1f}':>8}   {nf}")
    print()
    check(all(stats[r][1] < alphas[-1] for r in re_list),
          "measured CLmax inside the grid (positive stall spanned) at every Re")
    check(all(stats[r][4] is not None and stats[r][4] > alphas[0] for r in re_list),
          "a local cl minimum below 0 deg inside the grid (negative stall spanned) at every Re")
    cl = [stats[r][0] for r in re_list]
    cd = [stats[r][2] for r in re_list]
    check(all(b >= a - 0.02 for a, b in zip(cl, cl[1:])) and cl[-1] > cl[0],
          "CLmax grows with Re (each >= previous - 0.02, last > first)")
    check(all(b <= a * 1.05 for a, b in zip(cd, cd[1:])) and cd[-1] < cd[0],
          "CDmin falls with Re (each <= previous * 1.05, last < first)")

    # --- NeuralFoil comparison (reported, not asserted) --------------------------------------
    if os.path.exists(NF_CSV):
        nf = {}
        with open(NF_CSV) as f:
            for r in csv.DictReader(f):
                nf.setdefault(r["model_size"], {}).setdefault(float(r["Re"]), {})[
                    float(r["alpha_deg"])] = (float(r["cl"]), float(r["cd"]), float(r["cm"]))
        nf_lo, nf_hi = -10.0, 20.0
        sources = []
        if args.nf_xfoil and os.path.exists(args.nf_xfoil):
            _, _, _, rows2 = load(args.nf_xfoil)
            t2 = table(rows2)
            sources.append(("XFOIL run at that Re, measured points only",
                            {r: {a: v for a, v in t2[r].items() if v[3] == 0} for r in NF_RE
                             if r in t2}))
        res = sorted(t)
        sources.append(("this table interpolated in log10(Re) (all points)",
                        {r: interp_logre(t, res, r) for r in NF_RE}))
        for title, xs in sources:
            print(f"\nNeuralFoil 0.3.3 vs {title}, alpha {nf_lo:g}..{nf_hi:g} deg:")
            print("  Re      model   CLmax_xf (a)    CLmax_nf (a)    dCLmax   "
                  "CDmin_xf (a)      CDmin_nf (a)      dCDmin%")
            for r in NF_RE:
                if r not in xs:
                    continue
                cx, acx, dx, adx = clmax_cdmin(xs[r], nf_lo, nf_hi)
                for model in ("large", "xlarge"):
                    cn, acn, dn, adn = clmax_cdmin(nf[model][r], nf_lo, nf_hi)
                    print(f"  {r:<7.0e} {model:<7} {cx:.4f} ({acx:5.1f})  {cn:.4f} ({acn:5.1f})"
                          f"  {cn - cx:+.4f}  {dx:.5f} ({adx:5.1f})  {dn:.5f} ({adn:5.1f})"
                          f"  {100 * (dn - dx) / dx:+6.1f}")

    print(f"\nsha256 {hashlib.sha256(raw).hexdigest()}  {args.csv}")
    print(f"sha256 of the data part (no # lines) {hashlib.sha256(body.encode()).hexdigest()}")
    hd = [h for h in header if "sha256 of the data part" in h]
    if hd:
        check(hd[0].split()[-1] == hashlib.sha256(body.encode()).hexdigest(),
              "data sha256 matches the one in the header")
    print(f"\n{len(failures) == 0 and 'all checks passed' or 'FAILED: ' + '; '.join(failures)}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
