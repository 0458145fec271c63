"""What a gait lab reports: events and spatio-temporal figures on a synthetic walk, the inverse dynamics'
signs and normalisation on a standing body, its ground reaction force, the report's figures and keys."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from gait_synthetic import DT, SPEED, recording

from fsmtool.analysis.cycles import cut_cycles
from fsmtool.analysis.events import band_deviation, foot_placement, gait_events, spatiotemporal
from fsmtool.analysis.gait import analyse
from fsmtool.analysis.reference import reference
from fsmtool.analysis.series import gait_series

ROOT = Path(__file__).resolve().parents[1]
SVG = "{http://www.w3.org/2000/svg}"


def test_events_are_each_foots_landings_and_lift_offs():
    ts, _ = recording(duration=4.0)  # left down 0-0.6 s of each second, right 0.5-1.1 s
    events = gait_events(ts["contact"], ts["time"])
    assert events["left"]["heel_strike_s"] == pytest.approx([1.0, 2.0, 3.0], abs=DT)
    assert events["left"]["toe_off_s"] == pytest.approx([0.6, 1.6, 2.6, 3.6], abs=DT)
    assert events["right"]["heel_strike_s"] == pytest.approx([0.5, 1.5, 2.5, 3.5], abs=DT)
    assert events["right"]["toe_off_s"] == pytest.approx([0.1, 1.1, 2.1, 3.1], abs=DT)


def test_spatiotemporal_figures_and_their_human_bands():
    cycles = cut_cycles(gait_series(*recording()))
    free = reference("schwartz2008-free")
    st = spatiotemporal(cycles, None, free)
    assert st["cadence_steps_per_min"]["mean"] == pytest.approx(120.0, rel=0.01)
    assert st["speed_mps"]["mean"] == pytest.approx(SPEED, rel=0.01)
    assert st["stance_percent"]["mean"] == pytest.approx(60.0, abs=1.0)
    assert st["swing_percent"]["mean"] == pytest.approx(40.0, abs=1.0)
    assert st["double_support_percent"]["mean"] == pytest.approx(20.0, abs=1.0)
    # the bands are the reference's own figures, and nothing where it has none
    assert st["toe_off_percent"]["human"] == {"mean": 59.0, "sd": 2.0}
    assert st["swing_percent"]["human"] == {"mean": 41.0, "sd": 2.0}
    assert st["double_support_percent"]["human"] == {"mean": 19.0, "sd": 2.0}
    assert st["cadence_steps_per_min"]["human"] is None  # Schwartz's tables give no cadence
    assert st["step_length_m"]["mean"] is None  # no foot positions: no step length
    pinzone = spatiotemporal(cycles, None, reference("pinzone2014"))
    assert pinzone["cadence_steps_per_min"]["human"]["mean"] == pytest.approx(124.378)
    assert pinzone["toe_off_percent"]["human"] is None
    # 20 % double support against 19 +- 2: inside; toe-off 60 against 59 +- 2: inside; cadence: no band
    assert band_deviation(st) == 0.0
    slow = spatiotemporal(cut_cycles(gait_series(*recording(stance=0.75))), None, free)
    assert band_deviation(slow, ("toe_off_percent",)) == pytest.approx((75.0 - 59.0 - 2.0) / 2.0, abs=0.6)


def test_step_length_and_width_from_the_ankles_at_heel_strike():
    ts, tables = recording()
    cycles = cut_cycles(gait_series(ts, tables))

    def ankles(step):  # the landing foot 0.6 m ahead, the feet 0.15 m apart
        t = ts["time"][step]
        lands = 0 if abs(t - round(t)) < 0.01 else 1
        out = np.zeros((2, 3))
        out[lands, :2] = (SPEED * t, 0.075 if lands == 0 else -0.075)
        out[1 - lands, :2] = (SPEED * t - 0.6, -0.075 if lands == 0 else 0.075)
        return out

    lengths, widths = foot_placement(cycles, ts["com"], ankles, spatial=True)
    assert lengths == pytest.approx([0.6] * len(cycles))
    assert widths == pytest.approx([0.15] * len(cycles))
    assert foot_placement(cycles, ts["com"], ankles, spatial=False)[1] == []


@pytest.fixture(scope="module")
def standing():
    """A 3 s stand and its inverse dynamics over its last second."""
    from fsmtool.analysis.inverse import inverse_dynamics
    from fsmtool.load import load_file
    from fsmtool.sim.trial import simulate

    run = simulate(load_file(ROOT / "machines" / "stand.yaml"), duration=3.0, record=True)
    ts = run.timeseries
    index = np.arange(len(ts["time"]) - 2000, len(ts["time"]) - 1, 10)
    dt = run.metrics["control_dt_s"]
    return run, inverse_dynamics(run.biped, ts["qpos"], ts["qvel"], dt, index)


@pytest.mark.physics
def test_the_recorded_torques_are_the_inverse_dynamics_actuation(standing):
    run, dyn = standing
    assert np.allclose(dyn.actuator, run.timeseries["torque"][dyn.index], atol=1e-6)


@pytest.mark.physics
def test_a_standing_bodys_ankle_moment_holds_its_weight_ahead_of_the_ankles(standing):
    """The two ankles' plantarflexor moments carry the body above them, m_a g (x_a - x_ankle), less what its
    slow sway's forward acceleration takes, m a_x (z_a - z_ankle) (the feet stand still; the segments'
    own rotation and a_z are left out: 3 %)."""
    import mujoco

    from fsmtool.analysis.kinetics import ANGLE_SIGN

    run, dyn = standing
    biped, model, ts = run.biped, run.biped.model, run.timeseries
    data = mujoco.MjData(model)
    above = [b for b in range(1, model.nbody) if b not in biped.foot_bodies]
    mass = model.body_mass[above]
    legs = list(biped.channel_set.legs)
    ankles = [legs.index(biped.channel_set.leg("ankle", s)) for s in (0, 1)]
    accel = np.gradient(ts["com_vel"][:, 0], ts["time"])  # [m/s^2] the whole body's (its feet at rest)
    for row in range(0, dyn.index.size, 20):
        data.qpos[:] = ts["qpos"][dyn.index[row]]
        mujoco.mj_kinematics(model, data)
        com = mass @ data.xipos[above] / mass.sum()
        lever, height = com[0] - dyn.ankle[row, :, 0].mean(), com[2] - dyn.ankle[row, :, 2].mean()
        clinical = -ANGLE_SIGN["ankle"][0] * dyn.moment[row, ankles].sum() / dyn.mass  # [N m/kg]
        expected = (mass.sum() * 9.81 * lever - dyn.mass * accel[dyn.index[row]] * height) / dyn.mass
        assert lever > 0.02  # the test means something: the stand leans on its ankles
        assert clinical == pytest.approx(expected, rel=0.03)  # and plantarflexor + when the weight is ahead


@pytest.mark.physics
def test_a_standing_bodys_ground_force_is_its_weight(standing):
    _, dyn = standing
    feet = dyn.grf[:, :, 2] / dyn.weight  # [BW]
    assert feet.sum(axis=1).mean() == pytest.approx(1.0, abs=0.005)
    assert feet.mean(axis=0) == pytest.approx([0.5, 0.5], abs=0.05)
    assert np.abs(dyn.grf[:, :, :2]).max() < 0.05 * dyn.weight  # standing still: no shear to speak of


@pytest.mark.physics
def test_a_coarser_control_step_is_measured_by_forward_dynamics():
    """At 2 ms a control step (4 physics steps) the recorded qvel's differences are no one step's qacc: the
    states are evaluated by mj_forward with the recorded torques, which it applies exactly."""
    from fsmtool.analysis.inverse import _discrete, inverse_dynamics
    from fsmtool.load import load_file
    from fsmtool.sim.trial import simulate

    run = simulate(load_file(ROOT / "machines" / "stand.yaml"), duration=2.0, record=True, control_dt=0.002)
    ts, dt = run.timeseries, run.metrics["control_dt_s"]
    assert not _discrete(run.biped.model, dt)
    index = np.arange(len(ts["time"]) // 2, len(ts["time"]) - 1, 5)
    dyn = inverse_dynamics(run.biped, ts["qpos"], ts["qvel"], dt, index, ts["torque"])
    assert np.allclose(dyn.actuator, ts["torque"][index], atol=1e-9)
    assert (dyn.grf[:, :, 2].sum(axis=1) / dyn.weight).mean() == pytest.approx(1.0, abs=0.01)


def test_the_movement_analysis_profile_draws_a_bar_per_score(tmp_path):
    from fsmtool.report.kinetics import map_figure

    gait = {"reference": {"key": "pinzone2014"}, "gait_profile_score_deg": 9.5,
            "gait_profile_score_sagittal_deg": 8.0,
            "gait_variable_scores_deg": {"thigh": {"left": 7.0, "right": 8.0}, "knee": {"left": 12.0},
                                         "ankle": {"left": 5.0, "right": 6.0}}}
    root = ET.parse(map_figure(gait, tmp_path / "map.svg")).getroot()
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert {"thigh L", "thigh R", "knee L", "ankle R", "GPS", "GPS sagittal"} <= set(texts)
    assert "knee R" not in texts
    widths = sorted(float(r.get("width")) for r in root.iter(f"{SVG}rect") if r.get("fill") != "white"
                    and r.get("fill") not in ("none",) and r.get("height") and float(r.get("height")) < 30)
    assert len(widths) == 7 and widths[-1] > 1.5 * widths[0]  # knee's 12 deg against ankle's 5
    assert map_figure({"gait_variable_scores_deg": {}}, tmp_path / "none.svg") is None


@pytest.mark.physics
def test_a_report_holds_the_gait_labs_figures_and_files(tmp_path):
    from fsmtool.load import load_file
    from fsmtool.report.bundle import write_report
    from fsmtool.sim.trial import simulate

    run = simulate(load_file(ROOT / "machines" / "walk.yaml"), duration=5.0, record=True)
    write_report(run, tmp_path)
    gait = run.metrics["gait"]
    assert {"cycles", "cadence_steps_per_min", "human", "naturalness"} <= set(gait)  # kept
    assert set(gait["events"]) == {"left", "right"} and gait["events"]["left"]["heel_strike_s"]
    st = gait["spatiotemporal"]
    assert st["cadence_steps_per_min"]["mean"] == pytest.approx(gait["cadence_steps_per_min"], rel=1e-3)
    assert st["cadence_steps_per_min"]["human"] is not None and st["step_length_m"]["mean"] > 0.2
    assert st["step_width_m"]["mean"] is None  # a planar body
    kinetics = gait["kinetics"]["joints"]
    assert set(kinetics) == {"hip", "knee", "ankle"}
    assert kinetics["ankle"]["moment_n_m_per_kg"]["human"]["curve"] == "ankle_moment"
    assert kinetics["ankle"]["moment_n_m_per_kg"]["max"] > 0.3  # the stance ankle plantarflexes
    assert gait["grf"]["cycle_mean_total_bw"] == pytest.approx(1.0, abs=0.05)
    assert gait["reference"]["key"]
    for name in ("kinetics.svg", "grf.svg", "map.svg"):
        ET.parse(tmp_path / name)
    page = (tmp_path / "report.html").read_text()
    assert "What a gait lab reports" in page and 'src="kinetics.svg"' in page
    with np.load(tmp_path / "timeseries.npz") as npz:
        assert "qpos" not in npz.files and "qvel" not in npz.files
    json.dumps(gait, allow_nan=False)


@pytest.mark.slow
def test_a_walks_vertical_force_humps_and_its_mean_weight():
    from fsmtool.analysis.lab import lab_gait
    from fsmtool.analysis.series import run_series
    from fsmtool.load import load_file
    from fsmtool.sim.trial import simulate

    run = simulate(load_file(ROOT / "machines" / "simbicon_walk.yaml"), duration=12.0, record=True)
    lab = lab_gait(run.timeseries, run.biped, analyse(run_series(run)), reference("schwartz2008-free"))
    grf = lab.figures["grf"]
    for foot in ("left", "right"):  # SIMBICON's stiff landing: an impact, no loading hump, a push-off
        f = grf["feet"][foot]
        assert f["impact"]["stance_percent"] < 10 and f["impact"]["bw"] > 1.5
        assert f["first_peak"] is None and f["valley"] is None
        assert 50 < f["second_peak"]["stance_percent"] < 100
    assert grf["cycle_mean_total_bw"] == pytest.approx(1.0, abs=0.03)
    human = grf["human"]  # Schwartz's children: two humps above 1 BW about a valley near mid-stance
    assert human["reference"] == "schwartz2008-free" and human["impact"] is None
    assert human["first_peak"]["stance_percent"] < human["valley"]["stance_percent"] \
        < human["second_peak"]["stance_percent"]
    assert min(human["first_peak"]["bw"], human["second_peak"]["bw"]) > 1.0 > human["valley"]["bw"]
    assert lab.grf_stance.shape == (lab.grf_sides.size, 101)


def _batch(*recordings):
    """run_batch's layout of synthetic recordings: a sim axis after the step axis (time shared)."""
    from gait_synthetic import Program

    tss = [r[0] for r in recordings]
    ts = {k: (tss[0][k] if k == "time" else np.stack([t[k] for t in tss], axis=1)) for k in tss[0]}
    return ts, Program(recordings[0][1])


def test_the_search_terms_score_each_simulation():
    from gait_synthetic import human_curve

    from fsmtool.analysis.terms import NO_CYCLE, batch_event_deviation, batch_gait_profile

    human, stand = recording(curves=human_curve, thigh=True), recording()
    stand[0]["contact"] = np.ones_like(stand[0]["contact"])  # both feet down throughout: no cycle
    ts, program = _batch(human, recording(), recording(stance=0.75), stand)
    gps = batch_gait_profile(ts, program)
    assert gps[0] < 1.0 < 5.0 < gps[1]  # the human curves themselves, a 10 deg sine
    assert gps[3] == NO_CYCLE  # no steady cycle
    events = batch_event_deviation(ts, program, reference="schwartz2008-free")
    assert events[0] == pytest.approx(0.0)  # toe-off 60, double support 20: inside 59 +- 2, 19 +- 2
    # stance 75 %: toe-off (75 - 61) / 2 SDs out, double support 50 % (50 - 21) / 2
    assert events[2] == pytest.approx((75 - 61) / 2 + (50 - 21) / 2, rel=0.05)
    assert events[3] == NO_CYCLE


def _run_folder(path: Path, name: str, **walk) -> Path:
    """A run folder as `fsmtool simulate --out` leaves it, of a synthetic walk."""
    from fsmtool.body.channels import channel_labels
    from fsmtool.cli.outputs import MANIFEST, manifest
    from fsmtool.report.files import write_json
    from fsmtool.report.timeseries import write_timeseries

    ts, tables = recording(**walk)
    path.mkdir(parents=True)
    write_timeseries(path / "timeseries.npz", {**ts, **tables}, ["walk"], channel_labels())
    write_json(path / "metrics.json", {"machine": name, "kind": "machine", "model": "biped2d", "fell": False,
                                       "duration_s": 8.0, "simulated_s": 8.0, "distance_m": 9.6,
                                       "mean_speed_mps": 1.2, "sum_abs_joint_velocity": 100.0})
    write_json(path / MANIFEST, manifest("simulate", name, ["metrics.json", "timeseries.npz"]))
    return path


def test_compare_shows_the_gait_labs_figures_side_by_side(tmp_path):
    import re

    from gait_synthetic import human_curve

    from fsmtool.analysis.folder import read_run
    from fsmtool.report.compare import entries, write_compare

    runs = [_run_folder(tmp_path / "a", "human", curves=human_curve, thigh=True),
            _run_folder(tmp_path / "b", "sine", stance=0.75)]
    items = entries([read_run(p) for p in runs])
    (tmp_path / "cmp").mkdir()
    write_compare(items, tmp_path / "cmp")
    page = (tmp_path / "cmp" / "compare.html").read_text()

    def cells(label):
        row = re.search(rf"<tr><th>{re.escape(label)}.*?</tr>", page).group(0)
        return [re.sub(r"<[^>]+>", "", c).split(" ")[0] for c in re.findall(r"<td[^>]*>.*?</td>", row)]

    assert cells("human reference") == ["pinzone2014", "pinzone2014"]
    assert cells("toe-off (% of the cycle") == ["60.0", "75.0"]
    assert float(cells("knee r")[0]) > 0.99 and float(cells("knee RMS")[0]) < 1.0
    gps = [float(c) for c in cells("Gait Profile Score, sagittal")]
    assert gps[0] < 1.0 < gps[1]
    for label in ("thigh GVS", "ankle GVS", "Gait Profile Score [deg]", "cadence", "double support"):
        assert len(cells(label)) == 2, label
    record = json.loads((tmp_path / "cmp" / "compare.json").read_text())["runs"]
    assert record[1]["toe_off_percent"] == pytest.approx(75.0, abs=0.5)
    assert record[0]["gps_sagittal_deg"] < 1.0 and record[0]["reference"] == "pinzone2014"
