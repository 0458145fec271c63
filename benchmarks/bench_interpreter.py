"""Cost of fsmtool's interpreter against raw MuJoCo on the bundled biped, measured in one run.

    python benchmarks/bench_interpreter.py [--repeat 3] [--rounds 7] [--json out.json]

fsmtool runs on both control steps: the native C step (the default) and the numpy step
(FSMTOOL_NATIVE=0), each configuration in its own subprocess with the variable set.

Every configuration runs in its own subprocess (so that its peak memory is its own) on the same model
and the same trajectory: the SIMBICON walk (machines/simbicon_walk.yaml). The raw references replay the
torques fsmtool computed for that walk, open loop, so MuJoCo integrates the same motion with the same
contacts. Each configuration is run --repeat times and the fastest run is kept: other processes on the
machine only ever make a run slower. Figures are per physics step of one simulation.

Then the targets of issue 13 are measured as ratios in one process each (``paired``): the reference
(raw mj_step, or native rollout) and fsmtool's native step alternate --rounds times, so that a busy spell
of a shared machine falls on both alike, and every round gives one ratio; the median and the range are
printed. Every timed fsmtool run includes its set-up (compile of the gains, tables, the batch); the
process's one-off imports and library loads are not per physics step and are left out by a warm-up run.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
from pathlib import Path

from references import (
    BATCH_DURATION,
    MACHINE,
    ROOT,
    SINGLE_DURATION,
    _raw_mj_step,
    _raw_rollout,
    _timed,
    raw_batch_step,
    raw_mj_step,
    raw_rollout,
)

BATCHES = (64, 256)
RECORD_DURATION = 20.0  # [s] simulated, the recording comparison (a report run of the walk)
CONTROL_DTS = (None, 0.001, 0.002)  # [s] None: every 0.5 ms physics step
STEPS = ("native", "numpy")


def fsmtool_recorded(record: bool):
    """One simulate() of the walk at 0.5 ms control, with or without the report's time series."""
    from fsmtool.load.machine import load_machine
    from fsmtool.sim.trial import simulate

    machine = load_machine(MACHINE)
    simulate(machine, duration=0.5, record=record)  # warm caches (model, imports)
    holder = {}

    def go():
        holder["run"] = simulate(machine, duration=RECORD_DURATION, record=record)
        return holder["run"].metrics["physics_steps"]

    return _timed(go)


def _fsmtool_run(n: int, nthread: int, control_dt, duration: float):
    """(go, holder): fsmtool's interpreter, n simulations of the walk, each with its own FSM, on nthread
    threads, after one short warm-up run (imports, the extension's load)."""
    from fsmtool.load.machine import load_machine
    from fsmtool.sim.params import BatchParams
    from fsmtool.sim.trial import Trial

    machine = load_machine(MACHINE)
    trial = Trial(machine, duration=duration, control_dt=control_dt, nthread=nthread)
    params = BatchParams.repeat(trial.program, n)
    Trial(machine, duration=0.01, control_dt=control_dt, nthread=nthread).run(params)  # warm caches
    holder = {}

    def go():
        holder["batch"] = trial.run(params)
        return sum(s.physics_steps for s in holder["batch"].sims)

    return go, holder


def fsmtool_run(n: int, nthread: int, control_dt, duration: float):
    go, holder = _fsmtool_run(n, nthread, control_dt, duration)
    result = _timed(go)
    first = holder["batch"].sims[0]
    result.update(speed_mps=first.mean_speed_mps, fell=first.fell)
    return result


def paired(n: int, control_dt, rounds: int) -> dict:
    """Reference and fsmtool (native step) alternately in this process, ``rounds`` times after one warm-up
    round: n = 1 against raw mj_step, a batch (2 threads) against native rollout. Per round: the CPU and
    wall time per simulation step of each and their ratio (fsmtool / reference)."""
    if n == 1:
        start, reference, _ = _raw_mj_step(control_dt)
        ours, _ = _fsmtool_run(1, 1, control_dt, SINGLE_DURATION)
    else:
        start, reference, _ = _raw_rollout(n, 2, control_dt)
        ours, _ = _fsmtool_run(n, 2, control_dt, BATCH_DURATION)
    rows = {"reference": [], "fsmtool": []}
    for round_ in range(rounds + 1):
        start()
        one = {"reference": _timed(reference), "fsmtool": _timed(ours)}
        if round_:  # the first is the warm-up
            for name, result in one.items():
                rows[name].append(result)
    per_step = lambda r, key: r[key] / r["sim_steps"] * 1e6  # noqa: E731
    out = {name: {key: [per_step(r, key) for r in runs] for key in ("cpu_s", "wall_s")}
           for name, runs in rows.items()}
    for key in ("cpu_s", "wall_s"):
        out[f"ratio_{key}"] = [a / b for a, b in zip(out["fsmtool"][key], out["reference"][key], strict=True)]
    return out


CONFIGS = {
    "raw_mj_step": lambda a: raw_mj_step(a["control_dt"]),
    "raw_rollout": lambda a: raw_rollout(a["n"], a["nthread"], a["control_dt"]),
    "raw_batch_step": lambda a: raw_batch_step(a["n"], a["nthread"], a["control_dt"]),
    "fsmtool": lambda a: fsmtool_run(a["n"], a["nthread"], a["control_dt"], a["duration"]),
    "recorded": lambda a: fsmtool_recorded(a["record"]),
    "paired": lambda a: paired(a["n"], a["control_dt"], a["rounds"]),
}


def _child(spec: str) -> None:
    args = json.loads(spec)
    result = CONFIGS[args["kind"]](args)
    result["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps(result))


def _run_child(spec: dict) -> dict:
    env = {**os.environ, "FSMTOOL_NATIVE": "0" if spec.get("step") == "numpy" else "1"}
    out = subprocess.run([sys.executable, __file__, "--child", json.dumps(spec)], capture_output=True,
                         text=True, check=True, cwd=ROOT, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def measure_all(configs: dict[str, dict], repeat: int) -> dict[str, dict]:
    """Every configuration ``repeat`` times, round robin, so that a busy spell of the machine hits all
    alike; keeps the fastest wall time and the smallest CPU time of each (other processes only ever
    slow a run down) and the largest peak memory."""
    runs: dict[str, list[dict]] = {name: [] for name in configs}
    for _ in range(repeat):
        for name, spec in configs.items():
            runs[name].append(_run_child(spec))
    rows = {}
    for name, spec in configs.items():
        best = dict(min(runs[name], key=lambda r: r["wall_s"]))
        best["cpu_s"] = min(r["cpu_s"] for r in runs[name])
        best["peak_rss_mb"] = max(r["peak_rss_mb"] for r in runs[name])
        best["us_per_step"] = best["wall_s"] / best["sim_steps"] * 1e6
        best["steps_per_s"] = best["sim_steps"] / best["wall_s"]
        best["cpu_us_per_step"] = best["cpu_s"] / best["sim_steps"] * 1e6
        rows[name] = {**spec, **best}
    return rows


def _dedicated(ours: dict, native: dict) -> float:
    """Throughput ratio on two cores of our own, from CPU times: MuJoCo's workers do not spin, so the
    physics (the native run's CPU time) splits over both threads while the interpreter's own Python
    (the CPU time it adds) runs alone between steps. Other processes on the machine do not enter it.
    """
    physics = native["cpu_s"] / native["sim_steps"]
    python = max(ours["cpu_s"] / ours["sim_steps"] - physics, 0.0)
    return (physics / 2) / (physics / 2 + python)


def machine_info() -> dict:
    import mujoco
    import numpy

    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": len(os.sched_getaffinity(0)), "python": platform.python_version(),
            "numpy": numpy.__version__, "mujoco": mujoco.__version__, "platform": platform.platform(),
            "load_average": os.getloadavg()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--rounds", type=int, default=7, help="rounds of each paired target measurement")
    parser.add_argument("--paired-only", action="store_true", help="only the paired target measurements")
    parser.add_argument("--json", type=Path, help="also write every figure to this file")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        _child(args.child)
        return
    info = machine_info()
    targets = {n: _run_child({"kind": "paired", "step": "native", "n": n, "control_dt": None,
                              "rounds": args.rounds}) for n in (1, *BATCHES)}
    _print_targets(targets, info)
    if args.paired_only:
        if args.json:
            args.json.write_text(json.dumps({"machine": info, "targets": targets}, indent=1))
        return
    single, batched, recorded = {}, {}, {}
    label = lambda cdt: "0.5" if cdt is None else f"{cdt * 1e3:g}"  # noqa: E731
    for cdt in CONTROL_DTS:
        single[f"raw mj_step, control {label(cdt)} ms"] = {"kind": "raw_mj_step", "control_dt": cdt}
        for step in STEPS:
            single[f"fsmtool {step} n=1, control {label(cdt)} ms"] = {
                "kind": "fsmtool", "step": step, "n": 1, "nthread": 1, "control_dt": cdt,
                "duration": SINGLE_DURATION}
    for n in BATCHES:
        for cdt in CONTROL_DTS:
            common = {"n": n, "nthread": 2, "control_dt": cdt}
            batched[f"raw rollout n={n} 2 threads, control {label(cdt)} ms"] = {
                "kind": "raw_rollout", **common}
            batched[f"raw Batch.step n={n} 2 threads, control {label(cdt)} ms"] = {
                "kind": "raw_batch_step", **common}
            for step in STEPS:
                batched[f"fsmtool {step} n={n} 2 threads, control {label(cdt)} ms"] = {
                    "kind": "fsmtool", "step": step, **common, "duration": BATCH_DURATION}
    for step in STEPS:
        for record in (False, True):
            recorded[f"simulate {step}, {'recorded' if record else 'bare'}"] = {
                "kind": "recorded", "step": step, "record": record}
    rows = {**measure_all(single, 2 * args.repeat), **measure_all(batched, args.repeat),
            **measure_all(recorded, 2 * args.repeat)}
    info["load_average_end"] = os.getloadavg()

    print(f"machine: {info['cpu']}, {info['cores']} cores; Python {info['python']}, numpy {info['numpy']}, "
          f"MuJoCo {info['mujoco']}; load average {info['load_average'][0]:.2f} -> "
          f"{info['load_average_end'][0]:.2f}")
    print(f"{'configuration':52s} {'us/step':>8s} {'steps/s':>10s} {'cpu us':>7s} {'peak MB':>8s}")
    for name, row in rows.items():
        print(f"{name:52s} {row['us_per_step']:8.2f} {row['steps_per_s']:10.0f} "
              f"{row['cpu_us_per_step']:7.2f} {row['peak_rss_mb']:8.0f}")
    print("\nratios")
    for cdt in map(label, CONTROL_DTS):
        raw = rows[f"raw mj_step, control {cdt} ms"]
        for step in STEPS:
            one = rows[f"fsmtool {step} n=1, control {cdt} ms"]
            print(f"  single {step}, control {cdt} ms: {one['us_per_step'] / raw['us_per_step']:.2f}x raw "
                  f"mj_step by wall, {one['cpu_us_per_step'] / raw['cpu_us_per_step']:.2f}x by CPU time; "
                  f"walk {one['speed_mps']:.3f} m/s, fell {one['fell']}")
    for n in BATCHES:
        for cdt in map(label, CONTROL_DTS):
            native = rows[f"raw rollout n={n} 2 threads, control {cdt} ms"]
            bare = rows[f"raw Batch.step n={n} 2 threads, control {cdt} ms"]
            for step in STEPS:
                ours = rows[f"fsmtool {step} n={n} 2 threads, control {cdt} ms"]
                share = ours["steps_per_s"] / native["steps_per_s"]
                print(f"  batch {step} n={n}, control {cdt} ms: {share:.0%} of native rollout by wall (bare "
                      f"Batch.step loop {bare['steps_per_s'] / native['steps_per_s']:.0%}); "
                      f"peak memory {ours['peak_rss_mb']:.0f} MB")
    for step in STEPS:
        bare, rec = rows[f"simulate {step}, bare"], rows[f"simulate {step}, recorded"]
        print(f"  recording, {step}: simulate(record=True) {rec['wall_s']:.2f} s against "
              f"{bare['wall_s']:.2f} s bare: {rec['wall_s'] / bare['wall_s']:.2f}x "
              f"(CPU {rec['cpu_s'] / bare['cpu_s']:.2f}x)")
    if args.json:
        args.json.write_text(json.dumps({"machine": info, "rows": rows, "targets": targets}, indent=1))


def _spread(values: list[float], fmt: str) -> str:
    import statistics

    return (f"median {fmt.format(statistics.median(values))} ({fmt.format(min(values))} to "
            f"{fmt.format(max(values))} over {len(values)} rounds)")


def _print_targets(targets: dict, info: dict) -> None:
    """Issue 13's targets at 0.5 ms control, as measured by ``paired``."""
    print(f"issue 13 targets, each measured in one process, reference and fsmtool alternating "
          f"(load average {info['load_average'][0]:.2f} -> {os.getloadavg()[0]:.2f}):")
    for n, row in targets.items():
        if n == 1:
            for key, name in (("cpu_s", "CPU"), ("wall_s", "wall")):
                print(f"  one simulation, {name} time: fsmtool / raw mj_step "
                      f"{_spread(row[f'ratio_{key}'], '{:.3f}x')}")
        else:
            for key, name in (("cpu_s", "CPU"), ("wall_s", "wall")):
                share = [1 / r for r in row[f"ratio_{key}"]]
                print(f"  n = {n} on 2 threads, {name} time: share of rollout {_spread(share, '{:.1%}')}")
        ref, ours = row["reference"]["cpu_s"], row["fsmtool"]["cpu_s"]
        print(f"    CPU us per simulation step, reference {' '.join(f'{x:.2f}' for x in ref)}; "
              f"fsmtool {' '.join(f'{x:.2f}' for x in ours)}")


if __name__ == "__main__":
    main()
