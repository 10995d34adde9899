#!/usr/bin/env python3
"""Helper of compare_peers.sh (python3, standard library only).

  make_report.py meta   --phase start|end --file META.json ...   machine, load, command
  make_report.py record --runs RUNS.jsonl --code lammps|dem2d ... one timed run -> one JSON line
  make_report.py report --runs RUNS.jsonl --meta META.json --out DIR
      -> DIR/results.json, report.md, cost_vs_n.dat, cost_vs_n.gp, cost_vs_n.png

Cost is wall time of the timed loop per particle-step, in ns: LAMMPS from its line
"Loop time of X on P procs for S steps with N atoms" (X / (S N)); dem2d from
`dem2d bench --json` (ns_per_particle_step, the timed loop only, like LAMMPS' loop time).
"""
import argparse
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys

# The performance targets (docs/performance.md).
TARGET_RATIO = 4.0        # dem2d single thread at least 4x faster than LAMMPS single rank
TARGET_SPEEDUP = 1.8      # 2 threads at least 1.8x one thread, at N >= 18000
TARGET_SPEEDUP_MIN_N = 18000
TARGET_SCALING = 1.3      # cost at 72000 within 1.3x of cost at 4500
IDLE_LOAD = 0.5           # 1-min load average below which the machine is called idle at the start
FULL_CPU = 95.0           # % CPU a one-thread run gets when nothing else competes for its core

PEER_MODEL = {"plain": "hh", "thesis": "granroll"}
LAMMPS_NAME = {"hh": "gran/hooke/history", "granroll": "granular + rolling sds"}


def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def loadavg():
    with open("/proc/loadavg") as f:
        return [float(x) for x in f.read().split()[:3]]


# ---------------------------------------------------------------------------------------------
def cmd_meta(a):
    if a.phase == "start":
        lscpu = {}
        for line in sh("LC_ALL=C lscpu").splitlines():
            if ":" in line:
                k, v = line.split(":", 1)
                lscpu[k.strip()] = v.strip()
        mem_kb = 0
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    mem_kb = int(line.split()[1])
        sockets = int(lscpu.get("Socket(s)", "1") or 1)
        cores = int(lscpu.get("Core(s) per socket", "0") or 0) * sockets
        m = dict(
            command=a.command,
            date=datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            git_rev=sh("git -C '%s' rev-parse HEAD" % a.repo),
            git_dirty_files=len([l for l in sh("git -C '%s' status --porcelain" % a.repo).splitlines() if l.strip()]),
            dem2d=shown(a.dem2d, a.repo), build_type=a.build_type, work=a.work, peers=shown(a.peers, a.repo),
            sizes=[int(x) for x in a.sizes.split()], reps=int(a.reps), quick=bool(int(a.quick)),
            compiler=sh("c++ --version | head -1"),
            machine=dict(cpu_model=lscpu.get("Model name", platform.processor()), sockets=sockets,
                         cores=cores, threads_per_core=lscpu.get("Thread(s) per core", "?"),
                         nproc=int(sh("nproc") or os.cpu_count() or 0), memory_gb=round(mem_kb / 1048576.0, 1),
                         kernel=platform.release()),
            load_start=loadavg(),
        )
    else:
        with open(a.file) as f:
            m = json.load(f)
        m["load_end"] = [float(x) for x in a.load_end.split()] if a.load_end else loadavg()
        m["bits_1_vs_2_threads"] = a.bits
        m["date_end"] = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    with open(a.file, "w") as f:
        json.dump(m, f, indent=1)


# ---------------------------------------------------------------------------------------------
def parse_time(path):
    """GNU time -v: wall, %CPU, max RSS (of the largest process: one rank under mpirun)."""
    r = dict(wall_s=None, cpu_percent=None, maxrss_mb=None)
    if not os.path.exists(path):
        return r
    t = open(path).read()
    w = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", t)
    if w:
        r["wall_s"] = int(w.group(1) or 0) * 3600 + int(w.group(2)) * 60 + float(w.group(3))
    c = re.search(r"Percent of CPU this job got: (\d+)%", t)
    if c:
        r["cpu_percent"] = float(c.group(1))
    s = re.search(r"Maximum resident set size \(kbytes\): (\d+)", t)
    if s:
        r["maxrss_mb"] = int(s.group(1)) / 1024.0
    return r


def shown(path, repo):
    """A path as the report prints it: relative to the repository when it lies inside the
    repository's parent folder (the binary, the peers), else as given (a temporary folder)."""
    p, r = os.path.abspath(path), os.path.abspath(repo)
    if os.path.commonpath([p, os.path.dirname(r)]) == os.path.dirname(r):
        return os.path.relpath(p, r)
    return path


def cmd_record(a):
    rec = dict(code=a.code, block=a.block, model=a.model, N=a.n, par=a.par, steps=a.steps, rep=a.rep,
               load_before=a.load, cpu=a.cpu, log=os.path.abspath(a.log))
    tm = parse_time(a.time)
    if a.code == "lammps":
        txt = open(a.log).read()
        lt = re.search(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", txt)
        if not lt:
            sys.exit("make_report.py: no 'Loop time of' line in %s: did LAMMPS fail?" % a.log)
        loop, procs, steps, natoms = float(lt.group(1)), int(lt.group(2)), int(lt.group(3)), int(lt.group(4))
        if natoms != a.n or steps != a.steps or procs != a.par:
            sys.exit("make_report.py: %s ran %d atoms, %d steps on %d procs; expected %d, %d, %d"
                     % (a.log, natoms, steps, procs, a.n, a.steps, a.par))
        cpu = re.search(r"([\d.]+)% CPU use with", txt)
        th = re.findall(r"^\s*%d\s+%d\s+(\S+)\s+(\S+)" % (steps, natoms), txt, re.M)
        nb = re.search(r"Neighbor list builds = (\d+)", txt)
        rec.update(cost_ns=loop / (steps * natoms) * 1e9, loop_s=loop,
                   contacts_per_particle=float(th[-1][1]) if th else None,
                   rebuilds=int(nb.group(1)) if nb else None,
                   cpu_percent_lammps=float(cpu.group(1)) if cpu else None,
                   peak_rss_mb=tm["maxrss_mb"])
        rec["cpu_percent"] = tm["cpu_percent"]
    else:
        j = json.loads(open(a.log).read().strip().splitlines()[-1])
        if j["n"] != a.n or j["steps"] != a.steps or j["threads"] != a.par:
            sys.exit("make_report.py: %s ran %s grains, %s steps, %s threads; expected %d, %d, %d"
                     % (a.log, j["n"], j["steps"], j["threads"], a.n, a.steps, a.par))
        rec.update(cost_ns=j["ns_per_particle_step"], loop_s=j["ns_per_particle_step"] * 1e-9 * a.n * a.steps,
                   contacts_per_particle=j["contacts_per_particle"], rebuilds=j["rebuilds"],
                   wall_contacts=j.get("wall_contacts"), pairs_per_particle=j.get("pairs_per_particle"),
                   mass=j.get("mass"), peak_rss_mb=j["peak_rss_mb"], cpu_percent=tm["cpu_percent"],
                   state_hash=j.get("state_hash"), simd_width=j.get("simd_width"),
                   order=j.get("order"), reach=j.get("reach"))
    rec["process_wall_s"] = tm["wall_s"]
    with open(a.runs, "a") as f:
        f.write(json.dumps(rec) + "\n")
    unit = "rank" if a.code == "lammps" else "thread"
    print("  %-6s %-8s N=%-6d %d %s%s  r%d: %8.2f ns/particle-step, %.2f contacts/particle, CPU %s%%, load %s"
          % (a.code, a.model, a.n, a.par, unit, "s" if a.par > 1 else " ", a.rep, rec["cost_ns"],
             rec["contacts_per_particle"] or float("nan"),
             "%.0f" % rec["cpu_percent"] if rec["cpu_percent"] is not None else "?", a.load), flush=True)


# ---------------------------------------------------------------------------------------------
def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def fmt(x, p=2):
    return "—" if x is None else ("%.*f" % (p, x))


def cmd_report(a):
    runs = [json.loads(l) for l in open(a.runs) if l.strip()]
    meta = json.load(open(a.meta))
    os.makedirs(a.out, exist_ok=True)
    for r in runs:  # the version line LAMMPS writes first in its log: "LAMMPS (29 Sep 2021 - Update 2)"
        if r["code"] == "lammps" and os.path.exists(r["log"]):
            meta["lammps_version"] = open(r["log"]).readline().strip()
            break
    sizes = sorted({r["N"] for r in runs})

    def sel(code, model, N, par, block=None):
        return [r for r in runs if r["code"] == code and r["model"] == model and r["N"] == N and r["par"] == par
                and (block is None or r["block"] == block)]

    def stat(rs, key="cost_ns"):
        v = [r[key] for r in rs if r.get(key) is not None]
        return dict(median=med(v), min=min(v) if v else None, max=max(v) if v else None, n=len(v))

    # series: name -> (code, model, par, block)
    series = [
        ("dem2d plain, 1 thread", "dem2d", "plain", 1, "plain"),
        ("dem2d thesis, 1 thread", "dem2d", "thesis", 1, "thesis"),
        ("dem2d plain, 2 threads", "dem2d", "plain", 2, "threads"),
        ("dem2d thesis, 2 threads", "dem2d", "thesis", 2, "threads"),
        ("LAMMPS hh, 1 rank", "lammps", "hh", 1, "plain"),
        ("LAMMPS granroll, 1 rank", "lammps", "granroll", 1, "thesis"),
        ("LAMMPS hh, 2 ranks", "lammps", "hh", 2, "threads"),
        ("LAMMPS granroll, 2 ranks", "lammps", "granroll", 2, "threads"),
    ]
    S = {}
    for name, code, model, par, block in series:
        for N in sizes:
            S[(name, N)] = stat(sel(code, model, N, par, block))

    def c(name, N):
        return S.get((name, N), {}).get("median")

    # --- validity of the measurement ---
    one = [r for r in runs if r["par"] == 1]
    cpu_one = [r["cpu_percent"] for r in one if r.get("cpu_percent") is not None]
    min_cpu = min(cpu_one) if cpu_one else None
    med_cpu = med(cpu_one)
    load_start = meta.get("load_start", [None])[0]
    load_end = meta.get("load_end", [None])[0]
    loaded = (load_start is not None and load_start >= IDLE_LOAD) or (med_cpu is not None and med_cpu < FULL_CPU)
    full = set(sizes) == {4500, 18000, 72000}
    valid = not meta.get("quick") and not loaded
    qual = "" if valid else " (indicative only: %s)" % ", ".join(
        x for x in ["quick run, steps / 4" if meta.get("quick") else "",
                    "machine not idle" if loaded else ""] if x)

    L = []
    w = L.append
    w("# dem2d beside LAMMPS: cost per particle-step\n")
    w("Generated by `validation/bench/compare_peers.sh` (do not edit: rerun the script).\n")
    if not valid:
        w("> **Not a measurement to quote.** %s%s%s\n" % (
            "This was a `--quick` run (timed steps divided by 4). " if meta.get("quick") else "",
            ("The machine was not idle (1-min load %.2f at the start, %.2f at the end; median CPU share of the "
             "one-thread runs %s %%): other work competed for the cores, so the costs are inflated and noisy. "
             % (load_start, load_end if load_end is not None else float("nan"), fmt(med_cpu, 0))) if loaded else "",
            "Rerun on an otherwise idle machine, all three sizes, without `--quick`."))
    w("Every cost below is the median over %d runs; LAMMPS and dem2d were run alternately (A B A B ...) on the "
      "identical prepared pile (the peers' `data/prep_N*.data`, LAMMPS data format), so the ratios are measured in "
      "the same run on the same machine. LAMMPS cost = X / (S N) from *Loop time of X on P procs for S steps with "
      "N atoms*; dem2d cost = `ns_per_particle_step` of `dem2d bench --json` (timed loop only, as LAMMPS' loop "
      "time). Units: ns per particle-step.\n" % meta.get("reps", 3))

    w("## How this was produced\n")
    w("- command: `%s` (from the repository root), %s to %s" % (meta["command"].strip(), meta["date"], meta.get("date_end", "?")))
    w("- dem2d: `%s`, CMAKE_BUILD_TYPE=%s, %s; git %s%s" % (
        meta["dem2d"], meta["build_type"] or "?", meta.get("compiler", ""), meta["git_rev"][:12],
        " + %d uncommitted files" % meta["git_dirty_files"] if meta["git_dirty_files"] else ""))
    here = os.path.dirname(os.path.abspath(__file__))
    writer_rev = sh("git -C '%s' rev-parse HEAD" % here)
    if writer_rev and not writer_rev.startswith(meta["git_rev"]) and not meta["git_rev"].startswith(writer_rev):
        w("- tables written later from the same runs (`runs.jsonl`, no new timing) by `make_report.py report` at git %s"
          % writer_rev[:12])
    widths = sorted({r.get("simd_width") for r in runs if r.get("code") == "dem2d" and r.get("simd_width")})
    if widths:
        w("- dem2d pair loop: %s contacts per vector (`simd_width`; 4 = AVX2 build, -march=x86-64-v3, "
          "2 = SSE2), as `dem2d bench --json` printed it" % " / ".join(str(x) for x in widths))
    orders = sorted({r.get("order") for r in runs if r.get("code") == "dem2d" and r.get("order")})
    if orders:
        reach = {}
        for r in runs:
            if r.get("code") == "dem2d" and r.get("reach") is not None:
                reach.setdefault(r["N"], set()).add(r["reach"])
        w("- dem2d grain numbering: %s (`dem2d bench --order`; grid: the pile's grains renumbered strip by strip, "
          "strips one grid cell wide across the pile's shorter side, the same configuration; LAMMPS keeps its own "
          "spatial sort of the atoms, `atom_modify sort`, on by default and left so by the peers' inputs); reach = max(j - i) of a pair: %s" % (
              " / ".join(orders), ", ".join("%d at N %d" % (max(v), N) for N, v in sorted(reach.items()))))
    w("- LAMMPS: %s (Debian package), inputs `lammps/in.bench` + `model_hh.in` / `model_granroll.in` of the peers, "
      "run by the peers' `run_one.sh` (2 ranks: `mpirun --bind-to core -np 2`)" % (meta.get("lammps_version") or "?"))
    pinned = sorted({r.get("cpu") for r in runs if r.get("cpu")})
    if pinned:
        w("- one thread / one rank: pinned with `taskset -c`, pair r (LAMMPS then dem2d) on vCPU (r - 1) mod nproc "
          "(vCPUs used: %s), so both codes of a pair run on the same vCPU and the pairs take turns on the vCPUs "
          "(this machine's two vCPUs need not run at the same speed, docs/performance.md); 2 threads and 2 ranks are not pinned "
          "by the script (LAMMPS: `mpirun --bind-to core`)" % ", ".join(pinned))
    w("- piles: the peers' `gen_init.py N W out 1` + `lmp -in lammps/in.prep` (nfall 90000 / 60000 / 60000, nrelax 10000, "
      "g 5e5, gvisc 0.0025), in `%s/data/` (reused when present)" % meta["work"])
    w("- timed steps: %s%s; %d pairs per configuration" % (
        ", ".join("%d for N %d" % (sel_steps(runs, N), N) for N in sizes),
        " (`--quick`: the peers' 20000 / 5000 / 1250 divided by 4)" if meta.get("quick") else " (as the peers)",
        meta.get("reps", 3)))
    w("")
    mach = meta["machine"]
    w("## Machine\n")
    w("- CPU: %s; %d socket(s), %d cores, %s thread(s) per core; `nproc` = %d; memory %.1f GB; kernel %s" % (
        mach["cpu_model"], mach["sockets"], mach["cores"], mach["threads_per_core"], mach["nproc"],
        mach["memory_gb"], mach["kernel"]))
    w("- load average (1, 5, 15 min): start %s, end %s%s" % (
        " ".join("%.2f" % x for x in meta["load_start"]), " ".join("%.2f" % x for x in meta.get("load_end", [])),
        "" if not loaded else " — **not idle**"))
    w("- CPU share of the one-thread/one-rank runs (GNU time): median %s %%, lowest %s %% (about 100 %% when "
      "nothing else competes for the core)" % (fmt(med_cpu, 0), fmt(min_cpu, 0)))
    w("- The figures are meaningful only when the machine is otherwise idle; the load before each run is in "
      "`results.json` (`load_before`).\n")

    # --- single thread table ---
    w("## One thread: dem2d vs LAMMPS one rank\n")
    w("| model (dem2d / LAMMPS) | N | steps | dem2d ns/p-step, median [min–max] | LAMMPS ns/p-step, median [min–max] "
      "| LAMMPS / dem2d | each pair's LAMMPS / dem2d (r1 / r2 / ...) | contacts per particle dem2d / LAMMPS "
      "| rebuilds dem2d / LAMMPS |")
    w("|---|---|---|---|---|---|---|---|---|")
    ratios = {}
    for dm in ("plain", "thesis"):
        pm = PEER_MODEL[dm]
        for N in sizes:
            d = stat(sel("dem2d", dm, N, 1, dm))
            l = stat(sel("lammps", pm, N, 1, dm))
            r = l["median"] / d["median"] if d["median"] and l["median"] else None
            ratios[(dm, N)] = r
            dc = stat(sel("dem2d", dm, N, 1, dm), "contacts_per_particle")["median"]
            lc = stat(sel("lammps", pm, N, 1, dm), "contacts_per_particle")["median"]
            drb = "/".join(str(x["rebuilds"]) for x in sel("dem2d", dm, N, 1, dm))
            lrb = "/".join(str(x["rebuilds"]) for x in sel("lammps", pm, N, 1, dm))
            # a pair: LAMMPS then dem2d, back to back (on the same vCPU when pinned)
            by_rep = {x["rep"]: x["cost_ns"] for x in sel("dem2d", dm, N, 1, dm)}
            pair = [x["cost_ns"] / by_rep[x["rep"]] for x in sorted(sel("lammps", pm, N, 1, dm), key=lambda x: x["rep"])
                    if by_rep.get(x["rep"])]
            w("| %s / %s (%s) | %d | %d | %s [%s–%s] | %s [%s–%s] | **%s** | %s | %s / %s | %s / %s |" % (
                dm, pm, LAMMPS_NAME[pm], N, sel_steps(runs, N), fmt(d["median"]), fmt(d["min"]), fmt(d["max"]),
                fmt(l["median"]), fmt(l["min"]), fmt(l["max"]), fmt(r), " / ".join(fmt(x) for x in pair) or "—",
                fmt(dc), fmt(lc), drb, lrb))
    w("\nLAMMPS / dem2d is the ratio of the two medians (what the targets use); each pair's ratio shows how far "
      "the machine's speed moved from pair to pair.\n")
    w("dem2d's contacts per particle counts grain-grain contacts (2 C / N); LAMMPS' is `compute contact/atom` "
      "averaged (c_zmean) at the last step. Both read the same pile, so these should agree closely.\n")

    # --- threads table ---
    w("## Two threads\n")
    w("Own block, run alternately: dem2d 1 thread, dem2d 2 threads (each model), then LAMMPS 2 ranks "
      "(`mpirun -np 2`) for reference. LAMMPS 1 rank is from the block above.\n")
    w("| model | N | dem2d 1 thread | dem2d 2 threads | dem2d speed-up | two 1-thread processes at once | LAMMPS 1 rank "
      "| LAMMPS 2 ranks | LAMMPS speed-up | LAMMPS 2 ranks / dem2d 2 threads |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    # two one-thread processes at once (block "side", vCPU 0 and 1, same rep): their summed throughput
    # over that of one one-thread run (the threads block's median)
    def side_gain(dm, N, d1):
        per_rep = {}
        for r in sel("dem2d", dm, N, 1, "side"):
            per_rep.setdefault(r["rep"], []).append(r["cost_ns"])
        g = [d1 * sum(1.0 / x for x in xs) for xs in per_rep.values() if len(xs) == 2 and all(xs)]
        return (med(g), min(g) if g else None, max(g) if g else None) if d1 else (None, None, None)
    side = {}
    speedups = {}
    same_counts = True
    for dm in ("plain", "thesis"):
        pm = PEER_MODEL[dm]
        for N in sizes:
            d1 = stat(sel("dem2d", dm, N, 1, "threads"))["median"]
            d2 = stat(sel("dem2d", dm, N, 2, "threads"))["median"]
            l1 = stat(sel("lammps", pm, N, 1, dm))["median"]
            l2 = stat(sel("lammps", pm, N, 2, "threads"))["median"]
            sp = d1 / d2 if d1 and d2 else None
            speedups[(dm, N)] = sp
            sg = side_gain(dm, N, d1)
            side[(dm, N)] = sg[0]
            w("| %s / %s | %d | %s | %s | **%s** | %s [%s–%s] | %s | %s | %s | %s |" % (
                dm, pm, N, fmt(d1), fmt(d2), fmt(sp), fmt(sg[0]), fmt(sg[1]), fmt(sg[2]), fmt(l1), fmt(l2),
                fmt(l1 / l2 if l1 and l2 else None), fmt(l2 / d2 if l2 and d2 else None)))
            for key in ("contacts_per_particle", "wall_contacts", "pairs_per_particle", "rebuilds"):
                vals = {json.dumps(r.get(key)) for r in runs if r["code"] == "dem2d" and r["model"] == dm and r["N"] == N}
                same_counts &= len(vals) <= 1
    if any(v is not None for v in side.values()):
        w("\n**Two processes at once.** The column \"two 1-thread processes at once\" is the summed throughput of two "
          "`dem2d bench --threads 1` runs started together, one pinned to vCPU 0 and one to vCPU 1, over the throughput "
          "of one one-thread run of the block (median over pairs [range]): what this machine gives two independent "
          "jobs, such as `dem2d reproduce --jobs 2`. Where it is near 2 and the two-thread speed-up is not, the loss "
          "is inside one process (both threads share memory and wait for each other at every stage); where it is "
          "well below 2, the machine itself did not give two full cores at the time.\n")
    # state_hash: FNV-1a of the final grain state that `dem2d bench --json` prints (older records lack
    # the field; their JSON log still has it)
    def run_hash(r):
        if r.get("state_hash"):
            return r["state_hash"]
        try:
            return json.loads(open(r["log"]).read().strip().splitlines()[-1]).get("state_hash")
        except (OSError, ValueError, KeyError):
            return None
    hash_rows, hashes_same, hashes_seen = [], True, True
    for N in sizes:
        for dm in ("plain", "thesis"):
            rs = [r for r in runs if r["code"] == "dem2d" and r["model"] == dm and r["N"] == N]
            if not rs:
                continue
            hs = {r["par"]: set() for r in rs}
            for r in rs:
                hs[r["par"]].add(run_hash(r))
            allh = set().union(*hs.values())
            hashes_seen &= None not in allh
            hashes_same &= len(allh) == 1
            hash_rows.append("| %s | %d | %s | %s |" % (dm, N, ", ".join("%d thread(s): %d runs" % (p, sum(1 for r in rs if r["par"] == p)) for p in sorted(hs)),
                                                       ", ".join(sorted(str(h) for h in allh))))
    # The same dem2d configuration (1 thread) runs in two blocks: how far apart its medians are says
    # how much the machine's speed drifted during the run (it is a shared virtual machine).
    drift = []
    for dm in ("plain", "thesis"):
        for N in sizes:
            a_ = stat(sel("dem2d", dm, N, 1, dm))["median"]
            b_ = stat(sel("dem2d", dm, N, 1, "threads"))["median"]
            if a_ and b_:
                drift.append("%s %d: %s / %s (%+.0f %%)" % (dm, N, fmt(a_), fmt(b_), 100 * (b_ - a_) / a_))
    if drift:
        w("\n**Drift.** dem2d on one thread, same binary and pile, in its own model block against the threads block "
          "(ns/p-step): " + "; ".join(drift) + ". Differences well beyond the spread inside a block mean the "
          "machine's speed changed between blocks: compare codes only within a block (the ratios above), and "
          "read the speed-ups against that drift.\n")
    w("\n**Bit identity, 1 vs 2 threads.** Every dem2d run prints `state_hash`, a hash of the final grain state "
      "(positions, velocities, spins, forces); all runs of one model and N start from the same pile and run the same "
      "steps, so on 1 and 2 threads they must give one hash. In this run: %s.\n" % (
          "**one hash per model and N, whatever the thread count**" if hashes_same and hashes_seen
          else ("**hashes differ**" if hashes_seen else "**some runs printed no hash**")))
    if hash_rows:
        w("| model | N | runs | state_hash |\n|---|---|---|---|")
        for row in hash_rows:
            w(row)
    w("\nAlso identical in every run of a model and N: contacts per particle, wall contacts, candidate pairs and "
      "rebuilds (%s). The unit test `world/same_input_same_bits_on_one_and_two_threads` (tests/unit/test_world.cpp: "
      "a 4000-grain pile, 1500 steps, state compared with memcmp on 1 and 2 threads); in this run: %s.\n" % (
          "yes" if same_counts else "**NO**", meta.get("bits_1_vs_2_threads", "not run")))

    # --- scaling ---
    w("## Cost at N = 72000 over cost at N = 4500\n")
    scal = {}
    if 4500 in sizes and 72000 in sizes:
        w("| series | ns/p-step at 4500 | at 18000 | at 72000 | 72000 / 4500 |")
        w("|---|---|---|---|---|")
        for name, *_ in series:
            a0, a1 = c(name, 4500), c(name, 72000)
            scal[name] = a1 / a0 if a0 and a1 else None
            w("| %s | %s | %s | %s | **%s** |" % (name, fmt(a0), fmt(c(name, 18000)), fmt(a1), fmt(scal[name])))
        w("")
    else:
        w("Not measured: this run had N = %s (both 4500 and 72000 are needed).\n" % ", ".join(map(str, sizes)))

    # --- memory ---
    w("## Memory per grain (peak RSS / N)\n")
    w("Peak resident set size of the whole process (dem2d: getrusage in `dem2d bench`; LAMMPS: GNU time, one "
      "rank), divided by N. It includes the fixed cost of the program and its libraries, which dominates at small "
      "N; the marginal figure (difference between two sizes) is the cost of one more grain.\n")
    w("| code, model | N | peak RSS MB | bytes per grain |")
    w("|---|---|---|---|")
    mem = {}
    for code, model, block in (("dem2d", "plain", "plain"), ("dem2d", "thesis", "thesis"),
                               ("lammps", "hh", "plain"), ("lammps", "granroll", "thesis")):
        for N in sizes:
            rss = stat(sel(code, model, N, 1, block), "peak_rss_mb")["max"]
            mem[(code, model, N)] = rss
            w("| %s %s, 1 thread/rank | %d | %s | %s |" % (code, model, N, fmt(rss, 1),
                                                          fmt(rss * 1048576.0 / N if rss else None, 0)))
    marg = []
    if len(sizes) >= 2:
        n0, n1 = sizes[0], sizes[-1]
        for code, model in (("dem2d", "plain"), ("dem2d", "thesis"), ("lammps", "hh"), ("lammps", "granroll")):
            r0, r1 = mem.get((code, model, n0)), mem.get((code, model, n1))
            if r0 and r1:
                marg.append("%s %s %.0f" % (code, model, (r1 - r0) * 1048576.0 / (n1 - n0)))
        w("\nMarginal bytes per grain between N = %d and %d: %s.\n" % (n0, n1, "; ".join(marg)))
    else:
        w("\nMarginal bytes per grain: needs two sizes.\n")

    # --- targets ---
    w("## Targets%s\n" % qual)
    w("| target | measured | status |")
    w("|---|---|---|")
    targets = []

    def verdict(vals, ok):
        vals = [v for v in vals if v is not None]
        if not vals:
            return "NOT MEASURED"
        return ("PASS" if all(ok(v) for v in vals) else "MISS") + qual

    for dm, label in (("plain", "single thread, plain model >= 4x faster than LAMMPS gran/hooke/history"),
                      ("thesis", "thesis model (stick-slip + rolling) >= 4x faster than LAMMPS granular + rolling sds")):
        vals = [ratios.get((dm, N)) for N in sizes]
        st = verdict(vals, lambda v: v >= TARGET_RATIO)
        targets.append(dict(target=label, values={str(N): ratios.get((dm, N)) for N in sizes}, status=st))
        w("| %s | LAMMPS/dem2d = %s | **%s** |" % (label, ", ".join("%s at %d" % (fmt(ratios.get((dm, N))), N) for N in sizes), st))
    big = [N for N in sizes if N >= TARGET_SPEEDUP_MIN_N]
    vals = [speedups.get((dm, N)) for dm in ("plain", "thesis") for N in big]
    st = verdict(vals, lambda v: v >= TARGET_SPEEDUP)
    shown = ", ".join("%s %s at %d" % (dm, fmt(speedups.get((dm, N))), N) for dm in ("plain", "thesis") for N in sizes)
    if not big:
        shown += " (N < 18000 only: not the target's range)"
    targets.append(dict(target="2 threads >= 1.8x one thread at N >= 18000",
                        values={"%s_%d" % (dm, N): speedups.get((dm, N)) for dm in ("plain", "thesis") for N in sizes},
                        status=st))
    # beside it, what two independent one-thread processes got in the same block: a speed-up the
    # machine itself did not give two jobs at the time cannot be asked of two threads
    ceil = ", ".join("%s %s at %d" % (dm, fmt(side.get((dm, N))), N) for dm in ("plain", "thesis") for N in big
                     if side.get((dm, N)) is not None)
    if ceil:
        shown += "; two one-thread processes at once (same block): " + ceil
    w("| 2 threads >= 1.8x one thread at N >= 18000 (both models) | speed-up %s | **%s** |" % (shown, st))
    vals = [scal.get("dem2d plain, 1 thread"), scal.get("dem2d thesis, 1 thread")] if scal else []
    st = verdict(vals, lambda v: v <= TARGET_SCALING)
    targets.append(dict(target="cost at 72000 within 1.3x of 4500", values=dict(
        plain=scal.get("dem2d plain, 1 thread"), thesis=scal.get("dem2d thesis, 1 thread")), status=st))
    w("| dem2d cost at N 72000 within 1.3x of N 4500 (one thread) | %s | **%s** |" % (
        ("plain %s, thesis %s" % (fmt(scal.get("dem2d plain, 1 thread")), fmt(scal.get("dem2d thesis, 1 thread"))))
        if scal else "needs N 4500 and 72000", st))
    memtxt = "; ".join("%s at %d: %s B/grain" % (m, N, fmt(mem[("dem2d", m, N)] * 1048576.0 / N, 0))
                       for m in ("plain", "thesis") for N in sizes if mem.get(("dem2d", m, N)))
    if marg:
        memtxt += "; marginal " + "; ".join(x for x in marg if x.startswith("dem2d"))
    st = "REPORTED" if memtxt else "NOT MEASURED"
    targets.append(dict(target="memory per grain reported", values=memtxt, status=st))
    w("| memory per grain reported | dem2d %s | **%s** |" % (memtxt, st))
    w("")

    # --- figure ---
    dat = os.path.join(a.out, "cost_vs_n.dat")
    with open(dat, "w") as f:
        f.write("# cost per particle-step [ns] vs N: median, min, max per series (- = not measured)\n")
        f.write("# N " + " ".join('"%s" min max' % name for name, *_ in series) + "\n")
        for N in sizes:
            row = [str(N)]
            for name, *_ in series:
                s = S[(name, N)]
                row += ["%.4f" % s[k] if s[k] is not None else "-" for k in ("median", "min", "max")]
            f.write(" ".join(row) + "\n")
    gp = os.path.join(a.out, "cost_vs_n.gp")
    styles = ["lc rgb '#1f77b4' lw 2 pt 7", "lc rgb '#d62728' lw 2 pt 7", "lc rgb '#1f77b4' lw 2 pt 5 dt 3",
              "lc rgb '#d62728' lw 2 pt 5 dt 3", "lc rgb '#1f77b4' lw 2 pt 6 dt 2", "lc rgb '#d62728' lw 2 pt 6 dt 2",
              "lc rgb '#7f7f7f' lw 1 pt 4 dt 4", "lc rgb '#ff7f0e' lw 1 pt 4 dt 4"]
    with open(gp, "w") as f:
        f.write("# gnuplot cost_vs_n.gp (from this folder): cost per particle-step against N, dem2d and LAMMPS\n")
        f.write("set terminal pngcairo size 900,600 font 'sans,11'\nset output 'cost_vs_n.png'\n")
        f.write("set datafile missing '-'\nset logscale x\nset xrange [3000:110000]\nset xtics (4500, 18000, 72000)\n")
        # log y: equal ratios are equal distances, and a loaded machine's 2-thread outliers stay readable
        f.write("set logscale y\nset xlabel 'N (grains)'\nset ylabel 'wall time per particle-step [ns]'\n")
        f.write("set key outside right top\nset grid\n")
        f.write("set title '%s'\n" % ("dem2d vs LAMMPS, same pile, same run (median, bars min-max)"
                                      + ("" if valid else " - indicative only")))
        parts = []
        for i, (name, *_) in enumerate(series):
            col = 2 + 3 * i
            parts.append("'cost_vs_n.dat' using 1:%d:%d:%d with yerrorlines %s title '%s'" % (
                col, col + 1, col + 2, styles[i], name))
        f.write("plot " + ", \\\n     ".join(parts) + "\n")
    png_ok = False
    try:
        p = subprocess.run(["gnuplot", "cost_vs_n.gp"], cwd=a.out, capture_output=True, text=True, timeout=60)
        png_ok = p.returncode == 0 and os.path.exists(os.path.join(a.out, "cost_vs_n.png"))
        if not png_ok:
            sys.stderr.write("make_report.py: gnuplot failed: %s\n" % p.stderr.strip())
    except (OSError, subprocess.SubprocessError) as e:
        sys.stderr.write("make_report.py: gnuplot not run: %s\n" % e)
    w("## Figure\n")
    if png_ok:
        w("![cost per particle-step against N](cost_vs_n.png)\n")
    w("`cost_vs_n.png` from `cost_vs_n.gp` and `cost_vs_n.dat` (rerun: `gnuplot cost_vs_n.gp` in this folder). "
      "Solid: dem2d one thread; dotted: dem2d 2 threads; dashed: LAMMPS one rank; thin: LAMMPS 2 ranks. Blue: "
      "plain / hh, red: thesis / granroll.\n")
    w("## Files\n")
    w("- `results.json`: every run (code, block, model, N, threads or ranks, steps, cost, contacts, rebuilds, "
      "CPU share, peak RSS, load before the run, log path), the machine, the medians and the targets")
    w("- logs of every run: `%s/logs/` (LAMMPS logs and GNU time files, dem2d JSON)\n" % meta["work"])

    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(L))
    summary = {"%s|%d" % (name, N): S[(name, N)] for name, *_ in series for N in sizes}
    with open(os.path.join(a.out, "results.json"), "w") as f:
        json.dump(dict(meta=meta, runs=runs, medians_ns=summary,
                       ratio_lammps_over_dem2d={"%s|%d" % k: v for k, v in ratios.items()},
                       speedup_2_threads={"%s|%d" % k: v for k, v in speedups.items()},
                       two_processes_gain={"%s|%d" % k: v for k, v in side.items()},
                       scaling_72000_over_4500=scal, targets=targets, indicative_only=not valid,
                       all_sizes=full), f, indent=1)

    # what the script prints at the end
    print("== medians, ns per particle-step (LAMMPS / dem2d ratio)%s" % qual)
    for dm in ("plain", "thesis"):
        for N in sizes:
            print("  %-6s N=%-6d dem2d %7s  LAMMPS %-8s %7s  ratio %5s  2-thread speed-up %5s" % (
                dm, N, fmt(c("dem2d %s, 1 thread" % dm, N)), PEER_MODEL[dm],
                fmt(c("LAMMPS %s, 1 rank" % PEER_MODEL[dm], N)), fmt(ratios.get((dm, N))), fmt(speedups.get((dm, N)))))
    print("== targets")
    for t in targets:
        print("  %-12s %s" % (t["status"].replace(qual, "") if qual else t["status"], t["target"]))
    print("== wrote %s/{report.md,results.json,cost_vs_n.png,cost_vs_n.gp,cost_vs_n.dat}" % a.out)


def sel_steps(runs, N):
    s = {r["steps"] for r in runs if r["N"] == N}
    return s.pop() if len(s) == 1 else -1


# ---------------------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    m = sub.add_parser("meta")
    m.add_argument("--phase", choices=["start", "end"], required=True)
    m.add_argument("--file", required=True)
    for k in ("command", "repo", "dem2d", "build-type", "work", "peers", "sizes", "reps", "quick", "bits", "load-end"):
        m.add_argument("--" + k, default="")
    r = sub.add_parser("record")
    r.add_argument("--runs", required=True)
    r.add_argument("--code", choices=["lammps", "dem2d"], required=True)
    r.add_argument("--block", required=True)
    r.add_argument("--model", required=True)
    r.add_argument("--n", type=int, required=True)
    r.add_argument("--par", type=int, required=True)
    r.add_argument("--steps", type=int, required=True)
    r.add_argument("--rep", type=int, required=True)
    r.add_argument("--load", type=float, default=None)
    r.add_argument("--cpu", default="", help="vCPU the run was pinned to (taskset), empty if not pinned")
    r.add_argument("--log", required=True)
    r.add_argument("--time", required=True)
    p = sub.add_parser("report")
    p.add_argument("--runs", required=True)
    p.add_argument("--meta", required=True)
    p.add_argument("--out", required=True)
    a = ap.parse_args()
    {"meta": cmd_meta, "record": cmd_record, "report": cmd_report}[a.cmd](a)


if __name__ == "__main__":
    main()
