#!/usr/bin/python3
"""psplat and VTK side by side, in one run on one machine.

Renders the same 400,000 random splats at 512x512 with VTK's vtkPointGaussianMapper (unsorted
blending, and depth peeling) and with `psplat bench` (each backend psplat has), and the head CT
(ct_head.nrrd) with VTK's vtkFixedPointVolumeRayCastMapper and vtkSmartVolumeMapper and with
`psplat bench --scene scenes/head_ct.json`; prints Markdown tables with the ratios psplat / VTK
and the devices. Every time is one frame's, warm, the median over several frames: VTK's
Render() to completion, psplat's prepare (cull, sort, upload) plus draw (submission to fence).

Run it from anywhere (bench/vtk_compare.sh is the same); it installs python3-vtk9 and xvfb with
apt-get where they are missing (sudo when not root), and runs itself again under xvfb-run with
Debian's python3, which python3-vtk9 serves. docs/performance.md shows its output. The VTK
side (its window, timing and scenes) is bench/vtk_side.py.
"""

import argparse
import array
import collections
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from vtk_side import vtk_modules, vtk_footprint_check, vtk_splats, vtk_head_ct

REPO = Path(__file__).resolve().parent.parent
PACKAGES = ("python3-vtk9", "xvfb")
SYSTEM_PYTHON = "/usr/bin/python3"
UNDER_XVFB = "PSPLAT_VTK_COMPARE_UNDER_XVFB"
# A run under xvfb-run writes the case it is in to this file, so that the run before it can name
# the case an aborted run lost.
PROGRESS = "PSPLAT_VTK_COMPARE_PROGRESS"
ATTEMPTS = 5
NOT_BUILT = "n/a (not built)"


def log(message):
    print("vtk_compare: " + message, file=sys.stderr, flush=True)


# --- set-up ----------------------------------------------------------------------------------

def installed(package):
    status = subprocess.run(["dpkg-query", "-W", "-f=${Status}", package], capture_output=True, text=True)
    return status.returncode == 0 and "install ok installed" in status.stdout


def ensure_packages():
    missing = [p for p in PACKAGES if not installed(p)]
    if not missing:
        return
    log("installing " + " ".join(missing))
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    subprocess.run(sudo + ["apt-get", "update", "-qq"], check=True)
    subprocess.run(sudo + ["apt-get", "install", "-y", "-qq", "--no-install-recommends", *missing], check=True,
                   env={**os.environ, "DEBIAN_FRONTEND": "noninteractive"})


def note_case(name):
    """Say which case this run is drawing (under xvfb-run: into PROGRESS's file), so that an
    abort can be put down to the case it lost."""
    path = os.environ.get(PROGRESS)
    if path:
        Path(path).write_text(name)


def lost_runs_message(lost):
    """The sentence for runs that each aborted in the case `lost` names (one name a run)."""
    counts = collections.Counter(lost)
    if len(counts) == 1:
        return "vtk_compare: %s: the X server went away %d times" % (lost[0], len(lost))
    return "vtk_compare: the X server went away %d times, in %s" % (
        len(lost), "; ".join("%s (%d)" % (case, n) for case, n in counts.items()))


def run_with_retries(run_once, attempts=ATTEMPTS):
    """Call run_once(attempt, progress_file) -> (exit code, the X server's last lines) until a run
    ends other than by SIGABRT (VTK's abort when its X server goes away), at most `attempts`
    times; return that run's exit code. When every run aborted, exit non-zero with one sentence
    naming the case each lost (note_case's last word in progress_file)."""
    lost = []
    for attempt in range(attempts):
        with tempfile.NamedTemporaryFile(prefix="vtk_compare_case", suffix=".txt") as progress:
            code, server = run_once(attempt, progress.name)
            if code not in (-6, 134):  # not SIGABRT: done, or a failure of another kind
                return code
            case = Path(progress.name).read_text(errors="replace").strip() or "the start, before the first case"
        lost.append(case)
        log("run %d of %d aborted in %s (its X server went away?)%s" %
            (attempt + 1, attempts, case, "; the X server last wrote: " + " | ".join(server) if server else ""))
    sys.exit(lost_runs_message(lost))


def run_under_xvfb():
    """VTK's offscreen window needs an X display: run this script again under xvfb-run. On this
    machine the X server has vanished in the middle of runs (VTK then aborts: "bad X server
    connection"), once three runs in a row within two minutes, then not again; the run starts
    again on a fresh server, up to five times, and says what the X server last wrote, and, when
    all five abort, which case each lost."""
    def run_once(attempt, progress):
        env = {**os.environ, UNDER_XVFB: "1", PROGRESS: progress}
        with tempfile.NamedTemporaryFile(prefix="vtk_compare_xvfb", suffix=".log") as xlog:
            # -a finds a free display from -n on: start away from :99, which other xvfb-runs take first.
            command = ["xvfb-run", "-a", "-n", str(100 + (os.getpid() + 37 * attempt) % 800), "-e", xlog.name, "-s",
                       "-screen 0 1280x1024x24", SYSTEM_PYTHON, str(Path(__file__).resolve()), *sys.argv[1:]]
            result = subprocess.run(command, env=env)
            return result.returncode, Path(xlog.name).read_text(errors="replace").strip().splitlines()[-3:]
    sys.exit(run_with_retries(run_once))


def make_images_folder(folder):
    """--images: the folder, made with its parents where missing (VTK's PNG writer says "ran out
    of disk space" for a folder that does not exist); a sentence and exit 1 where it cannot be."""
    try:
        Path(folder).mkdir(parents=True, exist_ok=True)
    except OSError as e:
        sys.exit("vtk_compare: --images %s: the folder cannot be created (%s)" % (folder, e.strerror or e))


# --- the bench scene, as psplat bench makes it ----------------------------------------------

def mt19937(seed):
    """std::mt19937(seed): CPython's generator is the same Mersenne Twister; only the seeding
    differs, so set its state to the one std::mt19937's constructor computes."""
    import random
    state = [seed & 0xFFFFFFFF]
    for i in range(1, 624):
        state.append((1812433253 * (state[-1] ^ (state[-1] >> 30)) + i) & 0xFFFFFFFF)
    generator = random.Random()
    generator.setstate((3, tuple(state + [624]), None))
    return generator.getrandbits


def bench_splats(count, width, height, seed=1):
    """The positions of app/bench.cpp's makeBenchScene(count, d, {width, height}, seed), bit
    for bit: libstdc++'s uniform_real_distribution<double> takes two 32-bit draws per number
    (generate_canonical, low word first). Each splat draws x, y, depth, then three colour
    channels (the order in which C++ evaluates those three is unspecified; they are used here
    in draw order, which changes no timing). Returns float32 xyz, uint8 rgb, and the depth."""
    draw = mt19937(seed)
    below_one = math.nextafter(1.0, 0.0)

    def canonical():
        c = (draw(32) + draw(32) * 4294967296.0) / 18446744073709551616.0
        return c if c < 1.0 else below_one

    focal = 0.5 * height
    depth = 0.5 * focal  # before k: every --aa draws the same
    xyz = array.array("f", bytes(12 * count))
    rgb = array.array("B", bytes(3 * count))
    for i in range(count):
        x = (canonical() * width - 0.5 * width) * depth / focal
        y = (canonical() * height - 0.5 * height) * depth / focal
        z = depth * (1.0 + 1e-3 * canonical())
        xyz[3 * i:3 * i + 3] = array.array("f", (x, y, z))
        for c in range(3):
            rgb[3 * i + c] = min(255, int(canonical() * 256.0))
    return xyz, rgb, depth, focal


# --- psplat ----------------------------------------------------------------------------------

def psplat_bench(psplat, arguments, backend):
    """`psplat bench ARGUMENTS --json FILE [--backend B]`'s JSON, or None where it fails."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bench.json"
        command = [str(psplat), "bench", *arguments, "--json", str(out)] + (["--backend", backend] if backend else [])
        log("running " + " ".join(command))
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            log("psplat bench failed (exit %d): %s" % (result.returncode, result.stderr.strip()[-400:]))
            return None
        return json.loads(out.read_text())


def backends(psplat):
    """Which of raster and compute this psplat has: {name: the --backend value, or None for a
    psplat without the option (raster only)}; compute only where a tiny bench accepts it."""
    help_text = subprocess.run([str(psplat), "bench", "--help"], capture_output=True, text=True).stdout
    if "--backend" not in help_text:
        return {"raster": None}
    found = {"raster": "raster"}
    if psplat_bench(psplat, ["--splats", "1000", "--diameters", "2", "--repeat", "1"], "compute") is not None:
        found["compute"] = "compute"
    return found


def frame_ms(case):
    return case.get("frame_ms", case["prepare_ms"] + case["draw_ms"])


# --- the report ------------------------------------------------------------------------------

def ms(value):
    return NOT_BUILT if value is None else "%.0f" % value


def ratio(a, b):
    return NOT_BUILT if a is None or b is None else "%.2f" % (a / b)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--psplat", default=str(REPO / "build" / "psplat"), help="the psplat program")
    parser.add_argument("--splats", type=int, default=400000)
    parser.add_argument("--radii", default="2,4,8", help="footprint radii in pixels")
    parser.add_argument("--size", type=int, default=512, help="square image side in pixels")
    parser.add_argument("--frames", type=int, default=5,
                        help="timed frames per case (median); VTK's unsorted splats twice as many, in two halves")
    parser.add_argument("--peel-frames", type=int, default=3, help="timed frames per depth-peeled case")
    parser.add_argument("--peels", type=int, default=4, help="VTK's maximum number of depth peels (its default: 4)")
    parser.add_argument("--ct", default=str(REPO.parent / "shared" / "data" / "ct_head.nrrd"))
    parser.add_argument("--ct-scene", default=str(REPO / "scenes" / "head_ct.json"))
    parser.add_argument("--skip-splats", action="store_true")
    parser.add_argument("--skip-volume", action="store_true")
    parser.add_argument("--images", help="also write the head CT's images (VTK's and psplat's) to this folder")
    args = parser.parse_args()
    if args.images:
        make_images_folder(args.images)

    ensure_packages()
    if os.environ.get(UNDER_XVFB) != "1":
        run_under_xvfb()
    vtk_modules()
    from vtkmodules.vtkCommonCore import vtkVersion

    psplat = Path(args.psplat)
    if not psplat.exists():
        sys.exit("vtk_compare: %s does not exist; build it first (cmake --build build --target psplat)" % psplat)
    radii = [float(r) for r in args.radii.split(",")]
    size = args.size
    kinds = backends(psplat)
    log("psplat backends: " + ", ".join(kinds))
    load_before = os.getloadavg()
    started = time.time()
    lines = []
    gl_device = vk_device = None

    note_case("VTK's footprint check (one splat of radius 32 px)")
    measured, expected, peak = vtk_footprint_check(size)
    checks = ["VTK's footprint, checked: one splat of radius 32 px has a full width at half maximum of "
              "%d px on its centre row (a Gaussian with sigma = radius / 3: %.1f px)." % (measured, expected)]
    if abs(measured - expected) > 2.0:
        checks.append("**The footprint check failed: VTK's splats are not the size psplat's are.**")

    if not args.skip_splats:
        log("generating psplat bench's %d splats" % args.splats)
        xyz, rgb, depth, focal = bench_splats(args.splats, size, size)
        # Radius by radius, each psplat measurement between two halves of VTK's unsorted one,
        # so that a machine whose speed drifts (this one's does, 2-5x) drifts for both alike.
        vtk_rows, psplat_rows = {}, {}
        for r in radii:
            log("VTK, radius %g px: unsorted" % r)
            note_case("VTK unsorted, %d splats, radius %g px" % (args.splats, r))
            first, gl_device, _ = vtk_splats(xyz, rgb, r, depth, focal, size, False, 2, args.frames, args.peels)
            for name, flag in kinds.items():
                doc = psplat_bench(psplat, ["--splats", str(args.splats), "--diameters", "%g" % (2 * r),
                                            "--size", "%dx%d" % (size, size), "--repeat", str(args.frames)], flag)
                if doc is not None:
                    vk_device = doc["device"]
                    psplat_rows.setdefault(name, {})[r] = doc["cases"][0]
            log("VTK, radius %g px: unsorted, again" % r)
            note_case("VTK unsorted, %d splats, radius %g px (second half)" % (args.splats, r))
            second, _, _ = vtk_splats(xyz, rgb, r, depth, focal, size, False, 2, args.frames, args.peels)
            log("VTK, radius %g px: depth peeling" % r)
            note_case("VTK depth peeling, %d splats, radius %g px" % (args.splats, r))
            peeled, _, used = vtk_splats(xyz, rgb, r, depth, focal, size, True, 1, args.peel_frames, args.peels)
            vtk_rows[r] = (statistics.median(first + second), statistics.median(peeled), used)
        lines += ["### %s random splats at %dx%d" % (format(args.splats, ","), size, size), "",
                  "Milliseconds per frame, median; ratios psplat / VTK (below 1: psplat is faster). psplat: "
                  "`psplat bench --splats %d --diameters D --size %dx%d --repeat %d`, D twice the radius, "
                  "its frame_ms." % (args.splats, size, size, args.frames), "",
                  "| footprint radius px | VTK unsorted blend | VTK depth peeling | psplat raster | raster / unsorted | "
                  "raster / peeling | psplat compute | compute / unsorted | compute / peeling |",
                  "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for r in radii:
            unsorted, peeled, used = vtk_rows[r]
            cells = ["%g" % r, ms(unsorted), ms(peeled) + ("" if used else " (no peeling used)")]
            for name in ("raster", "compute"):
                case = psplat_rows.get(name, {}).get(r)
                t = frame_ms(case) if case else None
                cells += [ms(t), ratio(t, unsorted), ratio(t, peeled)]
            lines.append("| " + " | ".join(cells) + " |")
        split = []
        for name, rows in psplat_rows.items():
            split.append("%s " % name + ", ".join("%g px %.0f + %.0f" % (r, rows[r]["prepare_ms"], rows[r]["draw_ms"])
                                                   for r in radii if r in rows))
        lines += ["", "psplat's frames as prepare + draw ms: " + "; ".join(split) + "."]

    if not args.skip_volume:
        scene = json.loads(Path(args.ct_scene).read_text())
        vtk_volume, psplat_volume = {}, {}

        def vtk_row(kind):
            log("VTK head CT: " + kind)
            note_case("VTK head CT, " + kind)
            try:
                vtk_volume[kind] = vtk_head_ct(args.ct, scene, size, kind, 2, args.frames, args.images)
            except Exception as e:  # the GPU mode is an extra row; a failure there is reported
                log("VTK %s failed: %s" % (kind, e))
                vtk_volume[kind] = None

        # psplat between VTK's two CPU ray casters, as the splats are timed between VTK's halves.
        vtk_row("fixed-point")
        for name, flag in kinds.items():
            doc = psplat_bench(psplat, ["--scene", args.ct_scene, "--repeat", str(args.frames)], flag)
            if doc is not None:
                vk_device = doc["device"]
                psplat_volume[name] = doc["cases"][0]
        if "compute" in kinds:  # front to back with early termination: the same image within 2^-10
            doc = psplat_bench(psplat, ["--scene", args.ct_scene, "--repeat", str(args.frames), "--composite", "under"],
                               kinds["compute"])
            if doc is not None:
                psplat_volume["compute, under"] = doc["cases"][0]
        vtk_row("smart-raycast")
        vtk_row("smart-gpu")
        if args.images:
            subprocess.run([str(psplat), "render", args.ct_scene, "-o", str(Path(args.images) / "psplat_head.png")],
                           check=True, capture_output=True)
        raster = frame_ms(psplat_volume["raster"]) if "raster" in psplat_volume else None
        compute = frame_ms(psplat_volume["compute"]) if "compute" in psplat_volume else None
        under = frame_ms(psplat_volume["compute, under"]) if "compute, under" in psplat_volume else None
        names = {"fixed-point": "VTK vtkFixedPointVolumeRayCastMapper",
                 "smart-raycast": "VTK vtkSmartVolumeMapper, ray cast mode",
                 "smart-gpu": "VTK vtkSmartVolumeMapper, GPU mode (OpenGL on the same device)"}
        lines += ["", "### The head CT (ct_head.nrrd, 256x256x108) at %dx%d" % (size, size), "",
                  "Milliseconds per frame, median; ratios psplat / VTK. psplat: `psplat bench --scene %s --repeat %d`, "
                  "its frame_ms." % (os.path.relpath(args.ct_scene, REPO), args.frames), "",
                  "| renderer | ms | psplat raster / it | psplat compute / it | psplat compute under / it | image covered |",
                  "|---|---:|---:|---:|---:|---:|"]
        for kind, label in names.items():
            row = vtk_volume[kind]
            if row is None:
                lines.append("| %s | failed | | | | |" % label)
                continue
            t, covered, _, gl = row
            gl_device = gl_device or gl
            lines.append("| %s | %s | %s | %s | %s | %.0f%% |" % (label, ms(t), ratio(raster, t), ratio(compute, t),
                                                           ratio(under, t), 100 * covered))
        for name, t in (("raster", raster), ("compute", compute), ("compute, under", under)):
            case = psplat_volume.get(name)
            detail = " (%.0f + %.0f, %d splats)" % (case["prepare_ms"], case["draw_ms"], case["splats"]) if case else ""
            lines.append("| psplat %s, prepare + draw%s | %s | %s | %s | %s | |" % (name, detail, ms(t), ratio(raster, t),
                                                                                 ratio(compute, t), ratio(under, t)))
        fixed = vtk_volume.get("fixed-point")
        if fixed and fixed[2] is not None:
            lines += ["", "VTK's ray casters: a sample distance of %g world units along each ray (the default; voxels "
                      "are 0.96 x 0.96 x 1.5), one ray per pixel." % fixed[2]]

    load_after = os.getloadavg()
    header = ["Command: `bench/vtk_compare.sh%s`, %s." % ("".join(" " + a for a in sys.argv[1:]),
                                                       time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(started))),
              "VTK %s, OpenGL renderer: %s; psplat's Vulkan device: %s." % (vtkVersion.GetVTKVersion(), gl_device,
                                                                            vk_device),
              "Load average %.2f before, %.2f after (%d CPUs)." % (load_before[0], load_after[0], os.cpu_count()),
              ""] + checks + [""]
    print("\n".join(header + lines))


if __name__ == "__main__":
    main()
