"""Gait quality against the control period: the shipped walk and stand at control_dt = 0.5 ... 5 ms.

    python benchmarks/control_dt.py

For each control period: the walk on flat ground for 30 s, the walk against the 600 N pushes scenario
and the stand against the 100 N pushes scenario (20 s each): speed, fall, foot strikes, effort
(sum of |joint velocity| dt) and whether every push was survived.
"""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PERIODS = (None, 0.001, 0.002, 0.003, 0.004, 0.005)  # [s]; None: every physics step (0.5 ms)


def main() -> None:
    from fsmtool.load import load_file
    from fsmtool.sim.trial import simulate

    walk = load_file(ROOT / "machines" / "simbicon_walk.yaml")
    stand = load_file(ROOT / "machines" / "stand.yaml")
    pushes = load_file(ROOT / "machines" / "scenarios" / "pushes.yaml")
    stand_pushes = load_file(ROOT / "machines" / "scenarios" / "stand-pushes.yaml")
    print(f"{'control_dt':>10}  {'walk 30 s: m/s':>14} {'fell':>5} {'strikes':>7} {'effort':>7}"
          f"  {'walk+pushes':>11} {'survived':>8}  {'stand+pushes':>12} {'drift m':>7}")
    for period in PERIODS:
        flat = simulate(walk, duration=30.0, control_dt=period).metrics
        pushed = simulate(walk, duration=20.0, control_dt=period, scenario=pushes).metrics
        stood = simulate(stand, duration=20.0, control_dt=period, scenario=stand_pushes).metrics
        label = f"{(period or flat['timestep_s']) * 1e3:g} ms"
        survived = sum(bool(e.get("up_2s_later")) for e in pushed.get("perturbations", []))
        print(f"{label:>10}  {flat['mean_speed_mps']:14.3f} {str(flat['fell']):>5} {flat['steps']:7d} "
              f"{flat['sum_abs_joint_velocity']:7.0f}  {'fell' if pushed['fell'] else 'up':>11} "
              f"{survived:>4}/{len(pushed.get('perturbations', [])):<3}  "
              f"{'fell' if stood['fell'] else 'up':>12} {stood['distance_m']:7.3f}")


if __name__ == "__main__":
    main()
