#!/usr/bin/env python3
"""E212 airfoil polars from XFOIL on a common (Re, alpha) grid, for Solstice's propeller BEM.

Standard library only (Python 3.11).  Run from this directory:

    apt-get install -y xfoil xvfb
    pip download aerosandbox==4.2.10 --no-deps -d dl
    python3 polars.py --wheel dl/aerosandbox-4.2.10-py3-none-any.whl

What it does
------------
1. Coordinates: E212 in Selig format, from the UIUC airfoil database as shipped in the PyPI
   wheel aerosandbox 4.2.10 (member aerosandbox/geometry/airfoil/airfoil_database/e212.dat).
   With --wheel the file is extracted from the wheel; otherwise --coords names the .dat file.
   The file's sha256 is checked against EXPECTED_COORDS_SHA256 (override: --no-sha-check).
2. Grid: 13 Reynolds numbers log-spaced from 5e4 to 1e8, Re_k = 5e4 * 2000**(k/12), k = 0..12,
   each rounded to 4 significant figures (RE_LIST below), and 61 angles of attack
   alpha = -24, -23.2, ..., 24 deg (step 0.8 deg).  The range was chosen from an exploratory
   run (-24..26 deg, step 0.5, all 13 Re): E212's positive stall (alpha of CLmax) moves from
   about 10.5 deg at Re 5e4 to 22 deg at Re 1e8, its negative stall (first local minimum of
   cl below 0 deg) from about -7 deg to -22 deg, so -24..24 deg spans both at every Re with
   61 angles.
3. XFOIL (Debian xfoil 6.99) per Re, one process at a time: LOAD, PPAR N 160 (repanel),
   OPER, VISC Re, MACH 0, ITER 100, VPAR N 9 (Ncrit), PACC <file>, then ALFA for each angle.
   Two sequences per Re, each in its own XFOIL process: upward 0, 0.8, ..., 24 and downward
   0, -0.8, ..., -24 (alpha = 0 is run by both; the upward run's value is used if it
   converged), so that each angle starts from the previous angle's boundary-layer solution.
   XFOIL also runs the midpoint between grid angles (0.4 deg steps in all) as a continuation
   aid; off-grid points are not used.  A grid angle that fails to converge is retried:
   re-converge the last converged angle and walk to it in 0.2 deg steps; then INIT and a
   cold start; then, if still failed, re-converge the last converged angle (see run_sequence).
   XFOIL is driven line by line through pipes; it needs an X display, so one Xvfb server is
   started for the whole run (the same thing `xvfb-run -a xfoil` does) and killed at the end.
   Watchdog: if XFOIL prints nothing for WATCHDOG_S (8 s), or one angle takes more than
   ANGLE_CAP_S, or XFOIL dies, its process group is killed, the angle is recorded as
   `hang_killed` (or `crashed`) and a fresh XFOIL process continues the sequence at the next
   angle.  The fresh process first re-runs the last converged angle of that sequence (if any)
   as a warm start; that re-run is not used as data.
   Data come from the PACC polar files (alpha, CL, CD, CDp, CM, Top_Xtr, Bot_Xtr); an angle
   is `converged` iff XFOIL wrote it to the PACC file (XFOIL only adds converged points).
4. Holes (angles not converged at a given Re) are filled:
   filled=1 (along alpha): a hole with converged angles on both sides at the same Re is filled
     by monotone piecewise-cubic Hermite interpolation (PCHIP, Fritsch-Carlson slopes) through
     all converged points of that Re, separately for cl, cd, cm.  PCHIP stays within the range
     of the two bracketing converged values, so it never overshoots.
   filled=2 (across Re): a hole beyond the first or last converged angle of its Re is filled
     at the same alpha from the nearest lower and nearest higher Re rows that have a value
     there (measured or filled=1), linearly in log10(Re).  If only one side has a value, that
     nearest Re's value is copied (no extrapolation).
5. Output: e212_polars.csv (commented header, then re,alpha_deg,cl,cd,cm,filled sorted by Re
   then alpha) and e212_xfoil_raw.csv (every XFOIL result with cdp, top_xtr, bot_xtr and the
   status of each point), plus a log of every XFOIL session in work/.
"""

import argparse
import datetime as _dt
import hashlib
import math
import os
import re as _re
import select
import signal
import subprocess
import sys
import time
import zipfile

# ---------------------------------------------------------------------------------------------
# Fixed settings (documented in the CSV header)
# ---------------------------------------------------------------------------------------------
WHEEL_MEMBER = "aerosandbox/geometry/airfoil/airfoil_database/e212.dat"
EXPECTED_COORDS_SHA256 = "b60e283d62419702bdd9ba8e829698a741336524606187295eac03958157b9c7"


def _sig4(x):
    """Round to 4 significant figures."""
    return float(f"{x:.4g}")


RE_LIST = [_sig4(5e4 * 2000.0 ** (k / 12.0)) for k in range(13)]
ALPHA_MIN, ALPHA_MAX, ALPHA_STEP = -24.0, 24.0, 0.8
N_PANELS = 160
NCRIT = 9
MACH = 0.0
ITER = 100
WATCHDOG_S = 8.0       # silence that counts as a hang
ANGLE_CAP_S = 60.0     # wall-clock cap for one ALFA command even if XFOIL keeps printing
SETUP_CAP_S = 30.0
RETRY_SPAN = 2.4       # deg: retry a failed grid angle if the last converged one is this close
RETRY_STEP = 0.2       # deg: step of the walk from the last converged angle in a retry
RETRY_ORDER = ("walk", "init", "restore")   # order of the retries of a failed grid angle

PROMPT_RE = _re.compile(rb"[cs]>\s*$")   # every XFOIL prompt ends in "c>" or "s>"


def alpha_grid(amin, amax, step):
    n = int(round((amax - amin) / step))
    return [round(amin + i * step, 6) + 0.0 for i in range(n + 1)]


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 16), b""):
            h.update(chunk)
    return h.hexdigest()


def fmt_re(r):
    return f"{r:.4g}"


# ---------------------------------------------------------------------------------------------
# Coordinates
# ---------------------------------------------------------------------------------------------
def read_selig(path):
    """Read a Selig-format .dat file: name line, then x y pairs.  Returns (name, [(x, y)])."""
    with open(path, "r", encoding="ascii") as f:
        lines = [ln.strip() for ln in f if ln.strip()]
    name = lines[0]
    pts = []
    for ln in lines[1:]:
        x, y = (float(v) for v in ln.split()[:2])
        pts.append((x, y))
    if len(pts) < 20:
        raise ValueError(f"{path}: only {len(pts)} points")
    xs = [p[0] for p in pts]
    if abs(xs[0] - 1.0) > 1e-3 or abs(xs[-1] - 1.0) > 1e-3 or min(xs) > 1e-3:
        raise ValueError(f"{path}: not a Selig file running TE -> LE -> TE")
    return name, pts


def extract_from_wheel(wheel, dest):
    with zipfile.ZipFile(wheel) as z:
        data = z.read(WHEEL_MEMBER)
    with open(dest, "wb") as f:
        f.write(data)
    return dest


# ---------------------------------------------------------------------------------------------
# X display
# ---------------------------------------------------------------------------------------------
class VirtualDisplay:
    """One Xvfb server for the whole run (what `xvfb-run -a` does for each command)."""

    def __init__(self):
        r, w = os.pipe()
        self.proc = subprocess.Popen(
            ["Xvfb", "-displayfd", str(w), "-nolisten", "tcp", "-screen", "0", "800x600x16"],
            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True)
        os.close(w)
        buf = b""
        t0 = time.monotonic()
        while not buf.endswith(b"\n"):
            if time.monotonic() - t0 > 20 or self.proc.poll() is not None:
                raise RuntimeError("Xvfb did not start")
            ready, _, _ = select.select([r], [], [], 1.0)
            if ready:
                chunk = os.read(r, 64)
                if not chunk:
                    break
                buf += chunk
        os.close(r)
        self.display = ":" + buf.decode().strip()

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


# ---------------------------------------------------------------------------------------------
# One XFOIL process, driven line by line
# ---------------------------------------------------------------------------------------------
class XfoilHang(Exception):
    pass


class XfoilDied(Exception):
    pass


class Xfoil:
    def __init__(self, display, workdir, log):
        env = dict(os.environ)
        env["DISPLAY"] = display
        env["GFORTRAN_UNBUFFERED_PRECONNECTED"] = "y"   # flush prompts to the pipe at once
        self.log = log
        self.proc = subprocess.Popen(
            ["xfoil"], cwd=workdir, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, start_new_session=True)
        self.fd = self.proc.stdout.fileno()
        self.wait_prompt(SETUP_CAP_S)

    def wait_prompt(self, cap):
        """Read until XFOIL shows a prompt.  Raise XfoilHang on WATCHDOG_S of silence or
        after `cap` seconds in all; XfoilDied if the process ends."""
        buf = b""
        t0 = last = time.monotonic()
        while True:
            now = time.monotonic()
            if now - last > WATCHDOG_S:
                self.log.write(buf.decode("latin-1"))
                raise XfoilHang(f"silent for {now - last:.1f} s")
            if now - t0 > cap:
                self.log.write(buf.decode("latin-1"))
                raise XfoilHang(f"still running after {now - t0:.1f} s")
            ready, _, _ = select.select([self.fd], [], [], 0.5)
            if not ready:
                continue
            chunk = os.read(self.fd, 65536)
            if not chunk:
                self.log.write(buf.decode("latin-1"))
                raise XfoilDied(f"exit status {self.proc.wait()}")
            buf += chunk
            last = time.monotonic()
            if PROMPT_RE.search(buf):
                text = buf.decode("latin-1")
                self.log.write(text)
                return text

    def cmd(self, line, cap=SETUP_CAP_S):
        self.log.write(f"[[send: {line}]]\n")
        try:
            self.proc.stdin.write((line + "\n").encode())
            self.proc.stdin.flush()
        except BrokenPipeError:
            raise XfoilDied("stdin closed")
        return self.wait_prompt(cap)

    def kill(self):
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self.proc.wait()
        for s in (self.proc.stdin, self.proc.stdout):
            try:
                s.close()
            except OSError:
                pass

    def quit(self):
        try:
            self.proc.stdin.write(b"\nQUIT\n")
            self.proc.stdin.flush()
            self.proc.wait(5)
        except (BrokenPipeError, subprocess.TimeoutExpired):
            pass
        self.kill()


def enable_pacc(xf, pacc_name):
    xf.cmd("PACC")
    xf.cmd(pacc_name)         # polar save file
    xf.cmd("")                # no dump file


def setup_session(xf, coord_name, re_num):
    """LOAD, repanel, viscous settings, polar accumulation.  Checks what XFOIL echoes."""
    out = xf.cmd(f"LOAD {coord_name}")
    if "Number of input coordinate points" not in out:
        raise RuntimeError("XFOIL did not load the coordinates:\n" + out)
    xf.cmd("PPAR")
    xf.cmd(f"N {N_PANELS}")
    out = xf.cmd("")          # leave the change menu: XFOIL repanels
    if f"Number of panel nodes       {N_PANELS}" not in out:
        raise RuntimeError("PPAR did not set the panel count:\n" + out)
    xf.cmd("")                # back to the top menu
    xf.cmd("OPER")
    out = xf.cmd(f"VISC {re_num:.6g}")
    m = _re.search(r"Re =\s*([0-9.Ee+-]+)", out)
    if not m or abs(float(m.group(1)) / re_num - 1) > 1e-4:
        raise RuntimeError("VISC did not set Re:\n" + out)
    xf.cmd(f"MACH {MACH:g}")
    xf.cmd(f"ITER {ITER}")
    xf.cmd("VPAR")
    out = xf.cmd(f"N {NCRIT}")
    xf.cmd("")


def read_pacc(path):
    """Rows of an XFOIL polar save file: dict alpha -> (cl, cd, cdp, cm, top_xtr, bot_xtr)."""
    rows = {}
    if not os.path.exists(path):
        return rows
    with open(path) as f:
        lines = f.readlines()
    start = None
    for i, ln in enumerate(lines):
        if ln.strip().startswith("------"):
            start = i + 1
    if start is None:
        return rows
    for ln in lines[start:]:
        v = ln.split()
        if len(v) < 7:
            continue
        a = round(float(v[0]), 3)
        if a not in rows:                       # keep the first result for an angle
            rows[a] = tuple(float(x) for x in v[1:7])
    return rows


def converged(out):
    return "Point added to stored polar" in out


def walk_to(xf, a0, a1):
    """Re-converge at a0, then walk to a1 in steps of at most RETRY_STEP.  True if a1 converged."""
    if not converged(xf.cmd(f"ALFA {a0:g}", ANGLE_CAP_S)):
        return False
    n = max(2, math.ceil(abs(a1 - a0) / RETRY_STEP - 1e-9))
    out = ""
    for k in range(1, n + 1):
        b = round(a0 + (a1 - a0) * k / n, 6) + 0.0
        out = xf.cmd(f"ALFA {b:g}", ANGLE_CAP_S)
    return converged(out)


def cold_start(xf, a):
    """INIT (re-initialise the boundary layers) and ALFA a.  True if it converged."""
    if "will be initialized" not in xf.cmd("INIT"):
        xf.cmd("INIT")
    return converged(xf.cmd(f"ALFA {a:g}", ANGLE_CAP_S))


def run_sequence(display, workdir, coord_name, re_num, angles, tag, log):
    """Run one alpha sequence at one Re (angles in marching order, starting at 0).
    Returns dict alpha -> (status, values or None) for the grid angles.

    Between neighbouring grid angles XFOIL also runs the midpoint (continuation aid only).
    A grid angle that fails is retried: (1) if the last converged angle of the sequence is
    at most RETRY_SPAN away, XFOIL re-converges that angle and walks to the failed one in
    steps of at most RETRY_STEP (status converged_retry); (2) if that fails too, or does not
    apply, INIT (boundary layers re-initialised) and a cold-started ALFA at the failed angle
    (status converged_init); (3) if both fail, ALFA at the last converged angle again, so
    that the next angle continues from a converged neighbour.  (Tried on Re 3.344e5, 6.3e5,
    1e8: this order converged the most points; INIT before the walk, or no restore, left
    XFOIL on a bad branch past stall at 3.344e5 and lost 8 points there.)
    Points written to the PACC file at angles off the grid are ignored."""
    runlist = []
    for k, a in enumerate(angles):
        if k > 0:
            runlist.append((round(0.5 * (angles[k - 1] + a), 6) + 0.0, False))
        runlist.append((a, True))
    result = {}
    i = 0
    part = 0
    last_conv = None
    no_warm_at = None       # runlist index whose warm-up itself hung: skip the warm-up there
    setup_failures = 0
    while i < len(runlist):
        part += 1
        pacc = f"{tag}_p{part}.pol"
        if os.path.exists(os.path.join(workdir, pacc)):
            os.remove(os.path.join(workdir, pacc))
        log.write(f"\n=== {tag} part {part}: Re={re_num:g}, from alpha={runlist[i][0]:g} ===\n")
        xf = None
        phase = "setup"
        try:
            xf = Xfoil(display, workdir, log)
            setup_session(xf, coord_name, re_num)
            if last_conv is not None and no_warm_at != i:
                phase = "warm-up"               # warm start after a restart (not used as data)
                xf.cmd(f"ALFA {last_conv:g}", ANGLE_CAP_S)
            phase = "setup"
            enable_pacc(xf, pacc)
            while i < len(runlist):
                phase = "angle"
                a, on_grid = runlist[i]
                out = xf.cmd(f"ALFA {a:g}", ANGLE_CAP_S)
                ok = "Point added to stored polar" in out
                status = "converged"
                if not ok and on_grid:
                    for step in RETRY_ORDER:
                        if step == "walk" and last_conv is not None \
                                and abs(a - last_conv) <= RETRY_SPAN + 1e-9:
                            status = "converged_retry"
                            ok = walk_to(xf, last_conv, a)
                        elif step == "init":
                            status = "converged_init"
                            ok = cold_start(xf, a)
                        elif step == "restore" and last_conv is not None:
                            xf.cmd(f"ALFA {last_conv:g}", ANGLE_CAP_S)
                        if ok:
                            break
                if ok:
                    last_conv = a
                if on_grid:
                    result[a] = (status if ok else "not_converged", None)
                i += 1
            xf.quit()
        except (XfoilHang, XfoilDied) as e:
            if xf is not None:
                xf.kill()
            kind = "hang_killed" if isinstance(e, XfoilHang) else "crashed"
            where = runlist[i][0] if phase != "warm-up" else last_conv
            log.write(f"\n=== {tag}: {kind} in {phase} at alpha={where:g} ({e}) ===\n")
            print(f"    Re={fmt_re(re_num)} {tag}: {kind} in {phase} at alpha={where:g} "
                  f"({e}); restarting", flush=True)
            if phase == "angle":
                if runlist[i][1]:
                    result[runlist[i][0]] = (kind, None)
                i += 1
            elif phase == "warm-up":
                no_warm_at = i
            else:
                setup_failures += 1
                if setup_failures > 2:
                    raise RuntimeError(f"XFOIL setup failed repeatedly: {e}")
        vals = read_pacc(os.path.join(workdir, pacc))
        for a, v in vals.items():
            if a in result and result[a][0].startswith("converged") and result[a][1] is None:
                result[a] = (result[a][0], v)
    # a point XFOIL said converged but that is not in the file counts as not converged
    for a, (st, v) in list(result.items()):
        if st.startswith("converged") and v is None:
            result[a] = ("not_converged", None)
    return result


def run_re(display, workdir, coord_name, re_num, alphas, log):
    up = [a for a in alphas if a >= 0]
    down = sorted([a for a in alphas if a <= 0], reverse=True)
    tag = f"re{fmt_re(re_num)}"
    res_up = run_sequence(display, workdir, coord_name, re_num, up, tag + "_up", log)
    res_dn = run_sequence(display, workdir, coord_name, re_num, down, tag + "_down", log)
    merged = {}
    for a in alphas:
        if a in res_up and (a > 0 or res_up[a][1] is not None or a not in res_dn):
            merged[a] = res_up[a]
        else:
            merged[a] = res_dn[a]
    return merged


# ---------------------------------------------------------------------------------------------
# Hole filling
# ---------------------------------------------------------------------------------------------
def pchip_slopes(x, y):
    """Fritsch-Carlson monotone slopes (as in SciPy's PchipInterpolator)."""
    n = len(x)
    h = [x[k + 1] - x[k] for k in range(n - 1)]
    d = [(y[k + 1] - y[k]) / h[k] for k in range(n - 1)]
    m = [0.0] * n
    if n == 2:
        return [d[0], d[0]]
    for k in range(1, n - 1):
        if d[k - 1] * d[k] <= 0:
            m[k] = 0.0
        else:
            w1 = 2 * h[k] + h[k - 1]
            w2 = h[k] + 2 * h[k - 1]
            m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k])

    def end(h0, h1, d0, d1):
        s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
        if s * d0 <= 0:
            return 0.0
        if d0 * d1 <= 0 and abs(s) > abs(3 * d0):
            return 3 * d0
        return s

    m[0] = end(h[0], h[1], d[0], d[1])
    m[-1] = end(h[-1], h[-2], d[-1], d[-2])
    return m


def pchip_eval(x, y, m, xq):
    k = 0
    while k < len(x) - 2 and xq > x[k + 1]:
        k += 1
    h = x[k + 1] - x[k]
    t = (xq - x[k]) / h
    h00 = (1 + 2 * t) * (1 - t) ** 2
    h10 = t * (1 - t) ** 2
    h01 = t * t * (3 - 2 * t)
    h11 = t * t * (t - 1)
    return h00 * y[k] + h10 * h * m[k] + h01 * y[k + 1] + h11 * h * m[k + 1]


def fill_grid(raw, re_list, alphas):
    """raw[(re, a)] = (status, (cl, cd, cdp, cm, xt, xb) or None).
    Returns grid[(re, a)] = [cl, cd, cm, filled]."""
    grid = {}
    for r in re_list:
        conv = [a for a in alphas if raw[(r, a)][1] is not None]
        for a in conv:
            v = raw[(r, a)][1]
            grid[(r, a)] = [v[0], v[1], v[3], 0]
        if len(conv) < 2:
            continue
        # along alpha, interior holes only
        series = {}
        for j, name in ((0, "cl"), (1, "cd"), (2, "cm")):
            y = [grid[(r, a)][j] for a in conv]
            series[j] = (y, pchip_slopes(conv, y))
        for a in alphas:
            if (r, a) in grid or not (conv[0] < a < conv[-1]):
                continue
            grid[(r, a)] = [pchip_eval(conv, series[j][0], series[j][1], a) for j in range(3)]
            grid[(r, a)].append(1)
    # across Re, for holes beyond the converged range of their Re
    src = dict(grid)   # only measured and filled=1 values are used as sources
    lre = [math.log10(r) for r in re_list]
    for ir, r in enumerate(re_list):
        for a in alphas:
            if (r, a) in grid:
                continue
            lo = next((k for k in range(ir - 1, -1, -1) if (re_list[k], a) in src), None)
            hi = next((k for k in range(ir + 1, len(re_list)) if (re_list[k], a) in src), None)
            if lo is None and hi is None:
                raise RuntimeError(f"no Re has a value at alpha={a}: grid too wide")
            if lo is None or hi is None:
                k = lo if hi is None else hi
                vals = src[(re_list[k], a)][:3]
            else:
                w = (lre[ir] - lre[lo]) / (lre[hi] - lre[lo])
                vlo, vhi = src[(re_list[lo], a)], src[(re_list[hi], a)]
                vals = [(1 - w) * vlo[j] + w * vhi[j] for j in range(3)]
            grid[(r, a)] = list(vals) + [2]
    return grid


def stall_angles(raw, r, alphas):
    """alpha of CLmax over converged points, and the first local minimum of cl below 0 deg
    (walking down from 0 through converged points).  None if it is at the grid's end."""
    pts = [(a, raw[(r, a)][1][0]) for a in alphas if raw[(r, a)][1] is not None]
    if not pts:
        return None, None
    a_max, _ = max(pts, key=lambda p: p[1])
    if a_max == alphas[-1]:
        a_max = None
    down = [p for p in reversed(pts) if p[0] <= 0]
    a_neg = None
    for k in range(1, len(down) - 1):
        if down[k][1] < down[k - 1][1] and down[k][1] <= down[k + 1][1]:
            a_neg = down[k][0]
            break
    return a_max, a_neg


# ---------------------------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------------------------
def dpkg_version(pkg):
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True,
                             text=True, check=True).stdout.strip()
        return out
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--wheel", help="aerosandbox-4.2.10 wheel to extract e212.dat from")
    ap.add_argument("--coords", default=os.path.join(here, "e212.dat"),
                    help="Selig .dat file (written here when --wheel is given)")
    ap.add_argument("--no-sha-check", action="store_true")
    ap.add_argument("--re", help="comma-separated Re list (default: the 13 of RE_LIST)")
    ap.add_argument("--alpha", help="min:max:step in degrees (default -24:24:0.8); write as --alpha=-24:24:0.8")
    ap.add_argument("--out", default=os.path.join(here, "e212_polars.csv"))
    ap.add_argument("--raw", default=None, help="raw XFOIL results CSV "
                    "(default: e212_xfoil_raw.csv beside --out)")
    ap.add_argument("--workdir", default=os.path.join(here, "work"))
    ap.add_argument("--raw-only", action="store_true", help="skip filling and the main CSV")
    args = ap.parse_args(argv)

    t_start = time.monotonic()
    if args.wheel:
        extract_from_wheel(args.wheel, args.coords)
    coords_sha = sha256_file(args.coords)
    if coords_sha != EXPECTED_COORDS_SHA256 and not args.no_sha_check:
        sys.exit(f"{args.coords}: sha256 {coords_sha} != expected {EXPECTED_COORDS_SHA256}")
    name, pts = read_selig(args.coords)
    re_list = [float(s) for s in args.re.split(",")] if args.re else list(RE_LIST)
    if args.alpha:
        amin, amax, step = (float(s) for s in args.alpha.split(":"))
    else:
        amin, amax, step = ALPHA_MIN, ALPHA_MAX, ALPHA_STEP
    alphas = alpha_grid(amin, amax, step)
    if 0.0 not in alphas:
        sys.exit("the alpha grid must contain 0")

    os.makedirs(args.workdir, exist_ok=True)
    coord_name = "e212.dat"      # short name: XFOIL file names are limited in length
    with open(os.path.join(args.workdir, coord_name), "w") as f:
        f.write(name + "\n")
        for x, y in pts:
            f.write(f"{x:.5f} {y:.5f}\n")

    versions = {p: dpkg_version(p) for p in ("xfoil", "xvfb")}
    print(f"{name}: {len(pts)} points, sha256 {coords_sha}")
    print(f"xfoil {versions['xfoil']}, xvfb {versions['xvfb']}")
    print(f"{len(re_list)} Re x {len(alphas)} alpha", flush=True)

    raw = {}
    timing = {}
    disp = VirtualDisplay()
    try:
        with open(os.path.join(args.workdir, "xfoil_session.log"), "w") as log:
            for r in re_list:
                t0 = time.monotonic()
                res = run_re(disp.display, args.workdir, coord_name, r, alphas, log)
                timing[r] = time.monotonic() - t0
                for a in alphas:
                    raw[(r, a)] = res[a]
                bad = [a for a in alphas if res[a][1] is None]
                print(f"  Re={fmt_re(r):>8}: {len(alphas) - len(bad)}/{len(alphas)} converged "
                      f"in {timing[r]:.1f} s; missing {bad}", flush=True)
    finally:
        disp.close()
    t_xfoil = time.monotonic() - t_start

    raw_path = args.raw or os.path.join(os.path.dirname(os.path.abspath(args.out)),
                                        "e212_xfoil_raw.csv")
    with open(raw_path, "w") as f:
        f.write("re,alpha_deg,cl,cd,cdp,cm,top_xtr,bot_xtr,status\n")
        for r in re_list:
            for a in alphas:
                st, v = raw[(r, a)]
                if v is None:
                    f.write(f"{r:.6g},{a:g},,,,,,,{st}\n")
                else:
                    f.write(f"{r:.6g},{a:g},{v[0]:.4f},{v[1]:.5f},{v[2]:.5f},{v[3]:.4f},"
                            f"{v[4]:.4f},{v[5]:.4f},{st}\n")
    print(f"wrote {raw_path}")
    if args.raw_only:
        print(f"XFOIL time {t_xfoil:.1f} s")
        return

    grid = fill_grid(raw, re_list, alphas)
    rows = []
    for r in re_list:
        for a in alphas:
            cl, cd, cm, fl = grid[(r, a)]
            rows.append(f"{r:.6g},{a:g},{cl:.4f},{cd:.5f},{cm:.4f},{fl}\n")
    data_sha = hashlib.sha256(("re,alpha_deg,cl,cd,cm,filled\n" + "".join(rows))
                              .encode()).hexdigest()
    t_total = time.monotonic() - t_start

    status_count = {}
    for (r, a), (st, v) in raw.items():
        status_count[st] = status_count.get(st, 0) + 1
    h = []
    h.append("E212 airfoil polars (cl, cd, cm) from XFOIL on a common (Re, alpha) grid")
    h.append(f"made: {_dt.datetime.now(_dt.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')} "
             f"by polars.py (Python {sys.version.split()[0]}, standard library only)")
    h.append(f"tools: Debian xfoil {versions['xfoil']} (XFOIL 6.99) run under Xvfb from "
             f"Debian xvfb {versions['xvfb']}")
    h.append(f"coordinates: '{name}', {len(pts)} points, Selig format, UIUC airfoil database "
             f"as shipped in PyPI aerosandbox 4.2.10, wheel member {WHEEL_MEMBER}, "
             f"sha256 {coords_sha}")
    h.append(f"xfoil settings: PPAR N {N_PANELS} (repaneled, other paneling defaults), "
             f"VISC Re, MACH {MACH:g}, ITER {ITER}, VPAR N {NCRIT} (Ncrit {NCRIT}, free "
             f"transition, xtr 1.0 both sides)")
    h.append("sequencing: per Re, ALFA upward 0..max and downward 0..min in separate XFOIL "
             "processes, each angle continuing from the previous, with the midpoint between "
             "grid angles run as a continuation aid (not used); values from the PACC files")
    h.append(f"retries of a failed grid angle: re-converge the last converged angle and walk "
             f"to it in steps <= {RETRY_STEP:g} deg (if within {RETRY_SPAN:g} deg; status "
             f"converged_retry), else INIT + cold start (converged_init), else re-converge the "
             f"last converged angle before going on")
    h.append(f"watchdog: {WATCHDOG_S:g} s of silence (or {ANGLE_CAP_S:g} s on one angle) -> "
             "kill process group, mark angle hang_killed, restart at next angle after a "
             "warm-up ALFA at the last converged angle")
    h.append("Re list: " + ", ".join(f"{r:.6g}" for r in re_list)
             + " (5e4*2000**(k/12), k=0..12, rounded to 4 significant figures)")
    h.append(f"alpha grid: {amin:g} to {amax:g} deg step {step:g} ({len(alphas)} angles)")
    h.append("fill method: filled=0 converged XFOIL point; filled=1 hole between converged "
             "angles of the same Re, monotone cubic PCHIP (Fritsch-Carlson) along alpha "
             "through all converged points of that Re, separately for cl, cd, cm; filled=2 "
             "hole beyond the converged alpha range of its Re, linear in log10(Re) between "
             "the nearest lower and higher Re having a filled<=1 value at that alpha "
             "(one side only: nearest Re's value copied)")
    h.append("raw XFOIL point status: " + ", ".join(f"{k} {v}" for k, v in
                                                      sorted(status_count.items()))
             + " (see e212_xfoil_raw.csv, which also has cdp, top_xtr, bot_xtr)")
    h.append("filled points per Re (filled=1 / filled=2):")
    for r in re_list:
        n1 = sum(1 for a in alphas if grid[(r, a)][3] == 1)
        n2 = sum(1 for a in alphas if grid[(r, a)][3] == 2)
        h.append(f"  Re {r:>10.6g}: {n1:2d} / {n2:2d}")
    h.append("stall (converged points only): alpha of CLmax / alpha of the first local minimum "
             "of cl going down from 0 deg:")
    for r in re_list:
        pos, neg = stall_angles(raw, r, alphas)
        h.append(f"  Re {r:>10.6g}: {pos if pos is None else f'{pos:g}'} / "
                 f"{neg if neg is None else f'{neg:g}'} deg")
    h.append(f"run time: {t_total:.1f} s wall on this machine")
    h.append("sha256 of the data part (column line and rows, without these # lines): "
             + data_sha)
    h.append("regenerate: apt-get install -y xfoil xvfb && "
             "pip download aerosandbox==4.2.10 --no-deps -d dl && "
             "python3 polars.py --wheel dl/aerosandbox-4.2.10-py3-none-any.whl"
             + ("" if (not args.re and not args.alpha) else
                "".join(f" --{k}={v}" for k, v in (("re", args.re), ("alpha", args.alpha)) if v))
             + ("" if os.path.abspath(args.out) == os.path.join(here, "e212_polars.csv")
                else f" --out={os.path.relpath(args.out, here)}"))
    h.append("columns: re (Reynolds number), alpha_deg (deg), cl, cd, cm (about c/4), filled")
    with open(args.out, "w") as f:
        for line in h:
            f.write("# " + line + "\n")
        f.write("re,alpha_deg,cl,cd,cm,filled\n")
        f.writelines(rows)
    print(f"wrote {args.out}")
    print(f"run time {t_total:.1f} s")


if __name__ == "__main__":
    main()
