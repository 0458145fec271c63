"""Issue 11A on tiny recorded series (no physics): falls explained, state colours, torque limits, the CSV,
the page's sections, the summary lines and the video's labels and options."""

from __future__ import annotations

import csv
import zlib
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from fsmtool.errors import UsageError
from fsmtool.report.colours import FALL, PALETTE, state_colours
from fsmtool.sim.explain import AT_LIMIT_TOLERANCE, LIMIT_SHARE_WARN, fall_details, torque_limit_share
from fsmtool.sim.falls import FALL_TORSO_PITCH
from fsmtool.sim.metrics import SimResult

CHANNELS = ("torso", "a_l", "a_r", "b_l", "b_r", "c_l", "c_r")  # any names: reports read them from here
PHASES = (SimpleNamespace(machine="walk", state="lift", stance="left"),
          SimpleNamespace(machine="walk", state="reach", stance="left"),
          SimpleNamespace(machine="walk", state="lift", stance="right"),
          SimpleNamespace(machine="walk", state="reach", stance="right"))
LABELS = ["lift", "reach", "lift", "reach"]
FALL_AT = 0.8  # [s]


def _series(n: int = 200, dt: float = 0.005) -> dict:
    """A made-up recorded run of n control steps cycling through PHASES, with a NaN stance-hip target."""
    time = np.arange(n) * dt
    phase = (time // 0.1).astype(int) % 4
    angle = np.sin(time[:, None] + np.arange(7)) * 0.3
    target = angle + 0.05
    target[:, 2] = np.nan
    torque = np.linspace(-1, 1, n)[:, None] * np.array([150, 150, 150, 150, 80, 80])
    contact = np.stack([phase < 2, phase >= 2], axis=1)
    com = np.stack([time, np.zeros(n), 0.9 - 0.1 * time], axis=1)
    return {"time": time, "phase": phase, "angle": angle, "target": target, "torque": torque,
            "com": com, "com_vel": np.gradient(com, axis=0) / dt, "contact": contact}


A_FALL = {"time_s": FALL_AT, "summary": "torso pitched forward", "direction": "forward"}


# -- falls explained -----------------------------------------------------------------------------------------
@pytest.mark.parametrize(("pitch", "way"), [(-1.2, "forward"), (1.2, "backward")])
def test_a_pitch_fall_says_which_way_from_the_sign(pitch, way):
    reason, info = fall_details("torso-pitch", pitch, 0.8, [], 0.45, FALL_TORSO_PITCH)
    assert reason == f"torso pitched {way}: {pitch:+.2f} rad (|pitch| > {FALL_TORSO_PITCH} rad)"
    assert info["direction"] == way and info["summary"] == f"torso pitched {way}"
    assert info["body"] is None and info["torso_pitch_rad"] == pitch


def test_a_contact_fall_names_the_first_body_and_the_others():
    reason, info = fall_details("body-contact", -0.4, 0.5, ["shank_l", "thigh_l"], 0.45, 1.0)
    assert reason == "shank_l touched the ground first (with thigh_l); torso pitch -0.40 rad (forward)"
    assert info["body"] == "shank_l" and info["bodies_on_ground"] == ["shank_l", "thigh_l"]
    assert info["summary"] == "shank_l touched the ground first, falling forward"


def test_a_low_hip_fall_gives_the_height_the_limit_and_the_lean():
    reason, info = fall_details("hips-low", 0.3, 0.41, [], 0.45, 1.0)
    assert reason == "hips too low: 0.41 m above the lower ankle (< 0.45 m); torso pitch +0.30 rad (backward)"
    assert info["cause"] == "hips-low" and info["direction"] == "backward"


def test_simulated_time_is_the_fall_time_and_follows_the_duration_asked():
    values = dict(duration_s=10.0, fell=True, fall_time_s=0.5, fall_reason="x", distance_m=0.0,
                  mean_speed_mps=0.0, flight_fraction=0.0, steps=0, sum_abs_joint_velocity=0.0,
                  physics_steps=1000)
    out = SimResult(**values).to_dict()
    assert out["simulated_s"] == 0.5 and out["duration_s"] == 10.0
    assert list(out)[list(out).index("duration_s") + 1] == "simulated_s"
    assert SimResult(**(values | {"fell": False, "fall_time_s": None})).simulated_s == 10.0


# -- torque limits ------------------------------------------------------------------------------------------
def test_time_at_the_torque_limit_counts_within_the_tolerance_only():
    low, high = np.array([-100.0, -50.0]), np.array([100.0, 50.0])
    inside = 1 - AT_LIMIT_TOLERANCE / 2  # within the tolerance of the limit
    outside = 1 - 2 * AT_LIMIT_TOLERANCE
    torque = np.array([[100.0, 0.0], [-100 * inside, 50 * outside], [0.0, -50.0], [3.0, 4.0]])
    assert torque_limit_share(torque, low, high).tolist() == [0.5, 0.25]
    unlimited = torque_limit_share(torque, np.full(2, -np.inf), np.full(2, np.inf))
    assert unlimited.tolist() == [0.0, 0.0]


# -- state colours ------------------------------------------------------------------------------------------
def test_a_state_keeps_its_colour_whatever_else_is_in_the_report():
    def slot(key):
        return zlib.crc32(key.encode()) % len(PALETTE)

    assert state_colours(["walk/lift"])["walk/lift"] == PALETTE[slot("walk/lift")]
    keys = ["walk/lift", "walk/reach", "run/throw", "run/land", "stand/hold", "walk_run/x"]
    colours = state_colours(keys)
    unique = [k for k in keys if [slot(o) for o in keys].count(slot(k)) == 1]
    assert len(unique) >= 4  # the test means something only when most keys have a slot of their own
    for key in unique:  # alone or among others: the same colour
        assert colours[key] == state_colours([key])[key] == PALETTE[slot(key)]


def test_states_of_one_report_never_share_a_colour():
    keys = [f"m/s{i}" for i in range(len(PALETTE))]
    colours = state_colours(keys)
    assert len(set(colours.values())) == len(PALETTE)
    assert state_colours(list(reversed(keys))) == colours  # the order they come in does not matter


# -- the CSV ------------------------------------------------------------------------------------------------
def test_the_csv_has_a_column_per_channel_with_units_and_empty_nans(tmp_path):
    from fsmtool.report.timeseries import write_csv

    ts = _series(20)
    names = ["lift, nan", 'reach "x"', "lift, nan", 'reach "x"']  # quoting, and a name with "nan" in it
    write_csv(tmp_path / "t.csv", ts, names, [p.stance for p in PHASES], CHANNELS)
    rows = list(csv.reader((tmp_path / "t.csv").open(encoding="utf-8")))
    head = rows[0]
    assert head[:3] == ["time [s]", "state", "stance"]
    assert "angle_torso [rad]" in head and "torque_c_r [N m]" in head and "com_vel_z [m/s]" in head
    assert "contact_left [0/1]" in head and len(head) == 3 + 7 + 7 + 6 + 3 + 3 + 2
    assert len(rows) == 21 and rows[1][1] == "lift, nan" and rows[3][1] == "lift, nan"
    col = head.index("target_a_r [rad]")
    assert all(r[col] == "" for r in rows[1:])  # the NaN target of a stance hip
    col = head.index("angle_b_l [rad]")
    assert np.allclose([float(r[col]) for r in rows[1:]], ts["angle"][:, 3], rtol=0, atol=5e-7)  # 1 urad
    assert [r[-2] for r in rows[1:]] == [str(int(v)) for v in ts["contact"][:, 0]]


def test_csv_numbers_are_their_units_decimals_and_a_huge_one_falls_back_to_9_digits(tmp_path):
    from fsmtool.report.timeseries import DECIMALS, write_csv

    ts = _series(9000)  # more than one block of rows
    rng = np.random.default_rng(3)
    ts["angle"] = rng.normal(scale=2.0, size=ts["angle"].shape)
    ts["torque"] = rng.normal(scale=300.0, size=ts["torque"].shape)
    ts["angle"][:6, 1] = [0.0, -1e-9, -0.5, 0.9999999, 123.45678949, -999.0000004]
    names = ["lift", "reach", "lift", "reach"]
    write_csv(tmp_path / "t.csv", ts, names, [p.stance for p in PHASES], CHANNELS)
    rows = list(csv.reader((tmp_path / "t.csv").open(encoding="utf-8")))
    head = rows[0]
    col = head.index("angle_a_l [rad]")
    assert [r[col] for r in rows[1:7]] == ["0", "0", "-0.5", "1", "123.456789", "-999"]
    for key, width in (("angle", 7), ("torque", 6)):
        first = next(i for i, h in enumerate(head) if h.startswith(f"{key}_"))
        cells = np.array([r[first:first + width] for r in rows[1:]])
        digits = DECIMALS["rad" if key == "angle" else "N m"]
        assert np.array_equal(cells.astype(float), np.round(ts[key], digits))  # the nearest, no further off
        assert not any(c.endswith("0") and "." in c for c in cells.ravel())  # trailing zeros dropped
    assert [float(r[0]) for r in rows[1:]] == pytest.approx(ts["time"].tolist(), abs=5e-7)
    ts["torque"][5000, 2] = np.inf  # a blown-up run: its block of rows as %.9g, the rest fixed-point
    ts["com"][5001, 0] = 3e7
    write_csv(tmp_path / "big.csv", ts, names, [p.stance for p in PHASES], CHANNELS)
    big = list(csv.reader((tmp_path / "big.csv").open(encoding="utf-8")))
    assert len(big) == len(rows) and big[5001][head.index("torque_b_l [N m]")] == "inf"
    assert big[5002][head.index("com_x [m]")] == "30000000"
    assert big[1] == rows[1]
    col = head.index("angle_b_l [rad]")
    assert np.allclose([float(r[col]) for r in big[1:]], ts["angle"][:, 3], rtol=0, atol=5e-7)


# -- plots --------------------------------------------------------------------------------------------------
def _fall_columns(path: Path) -> np.ndarray:
    """Pixel columns of an image holding a vertical run of the fall's red."""
    import imageio.v3 as iio

    image = iio.imread(path)[..., :3].astype(int)
    red = np.array([int(FALL[i:i + 2], 16) for i in (1, 3, 5)])
    near = (np.abs(image - red).sum(axis=2) < 40)
    return np.flatnonzero(near.sum(axis=0) > 0.3 * image.shape[0])


def _plots(tmp_path, fall, events=None):
    from fsmtool.report.plots import write_plots

    ts = _series()
    low, high = np.full(6, -150.0), np.full(6, 150.0)
    return write_plots(ts, LABELS, tmp_path, channels=CHANNELS, torque_low=low, torque_high=high,
                       phases=PHASES, fall=fall, end=FALL_AT if fall else None, events=events,
                       at_limit={"a_l": 0.3})


def test_every_time_plot_marks_the_fall_at_one_and_the_same_x(tmp_path):
    written = _plots(tmp_path, A_FALL)
    assert [p.name for p in written] == ["joints.png", "com.png", "torso.png", "contacts.png", "torques.png"]
    columns = [_fall_columns(p) for p in written]
    assert all(len(c) for c in columns), [p.name for p, c in zip(written, columns, strict=True) if not len(c)]
    # the same time axis on every figure: the fall's line sits in the same pixel columns
    centres = [float(np.median(c)) for c in columns]
    assert max(centres) - min(centres) <= 1.5, centres


def test_without_a_fall_no_plot_has_its_mark(tmp_path):
    assert not any(len(_fall_columns(p)) for p in _plots(tmp_path, None))


def test_the_contacts_plot_is_shaded_with_the_states_like_the_others(tmp_path):
    import imageio.v3 as iio

    from fsmtool.report.colours import rgba

    written = {p.name: p for p in _plots(tmp_path, A_FALL)}
    lift = np.array(rgba(state_colours(["walk/lift", "walk/reach"])["walk/lift"])[:3]) * 255
    band = 0.25 * lift + 0.75 * 255  # the band's alpha over white

    def shaded(name):
        image = iio.imread(written[name])[..., :3].astype(float)
        return (np.abs(image - band).sum(axis=2) < 12).mean()

    assert shaded("contacts.png") > 0.02 and shaded("joints.png") > 0.02


# -- the page -----------------------------------------------------------------------------------------------
def _metrics(**more) -> dict:
    base = {"machine": "walk", "duration_s": 10.0, "simulated_s": FALL_AT, "fell": True,
            "fall_time_s": FALL_AT, "fall_reason": "torso pitched forward: -1.00 rad (|pitch| > 1.0 rad)",
            "fall": {**A_FALL, "cause": "torso-pitch", "body": None, "torso_pitch_rad": -1.0,
                     "hip_height_m": 0.8, "machine": "walk", "state": "reach", "stance": "right"},
            "distance_m": 0.5, "mean_speed_mps": 0.6, "steps": 2, "flight_fraction": 0.0,
            "sum_abs_joint_velocity": 3.0, "physics_steps": 1600, "wall_s": 0.1,
            "timeline": [{"t": 0.0, "machine": "walk", "state": "lift", "stance": "left", "segment": 0},
                         {"t": 0.3, "machine": "walk", "state": "reach", "stance": "right", "segment": 0}],
            "torque_at_limit": {"a_l": 0.35, "a_r": 0.05}}
    return base | more


def test_the_page_of_a_fall_says_so_first_and_never_claims_the_full_duration(tmp_path):
    from fsmtool.report.html import write_html

    text = write_html(tmp_path / "r.html", _metrics(), ["joints.png"]).read_text()
    head = text[:text.index("<table")]
    assert "FELL at 0.80 s" in head and "of 10 s asked" in head and "torso pitched forward" in head
    assert "in state reach, stance right" in head and "Only 0.80 s were simulated" in head
    assert '<h2 id="fall">' in text and "first body on the ground" in text
    assert "<th>simulated</th><td>0.8 s</td>" in text


def test_the_page_lists_segments_timeline_machines_and_torque_limits(tmp_path):
    from fsmtool.report.html import write_html

    segments = [{"machine": "walk", "t_start": 0.0, "t_end": 5.0, "distance_m": 6.0, "mean_speed_mps": 1.2,
                 "flight_fraction": 0.0},
                {"machine": "run", "t_start": 5.0, "t_end": 9.5, "distance_m": 11.0, "mean_speed_mps": 2.4,
                 "flight_fraction": 0.31}]
    text = write_html(tmp_path / "r.html", _metrics(segments=segments, fell=False), []).read_text()
    assert "<h2>Segments</h2>" in text
    assert "<td>run</td><td>5.00</td><td>9.50</td><td>11.00</td><td>2.40</td><td>31%</td>" in text
    assert "<th>machine</th><th>state</th>" in text  # the timeline's machine column
    colour = state_colours(["walk/lift", "walk/reach"])["walk/reach"]
    assert f'background:{colour}"></span>reach' in text and "right (R)" in text
    assert "<td>a_l</td><td><span class=\"fell\">35.0% (high)</span>" in text and "<td>5.0%</td>" in text
    assert "ran the whole 10 s" in text


def test_the_page_takes_a_further_section_after_the_plots(tmp_path):
    from fsmtool.report.html import write_html

    text = write_html(tmp_path / "r.html", _metrics(), ["joints.png"], extra=["<h2>More</h2>"]).read_text()
    assert text.index('src="joints.png"') < text.index("<h2>More</h2>") < text.index("State timeline")


# -- the summary --------------------------------------------------------------------------------------------
def test_the_summary_of_a_fall_gives_time_of_duration_direction_and_state():
    from fsmtool.cli.summary import summary

    text = summary(_metrics(), Path("o"))
    first = text.splitlines()[0]
    assert first.startswith("walk: FELL at 0.80 s of 10.0 s asked (torso pitched forward")
    assert "in reach (stance right); 0.80 s simulated" in first and "10.0 s simulated" not in text
    warning = [line for line in text.splitlines() if "warning" in line]
    assert warning == [f"  warning: at the torque limit more than {100 * LIMIT_SHARE_WARN:.0f}% of the "
                       "time: a_l 35%"]


def test_the_summary_warns_of_no_joint_below_the_limit_share():
    from fsmtool.cli.summary import summary

    metrics = _metrics(fell=False, simulated_s=10.0, torque_at_limit={"a_l": LIMIT_SHARE_WARN})
    text = summary(metrics, Path("o"))
    assert text.splitlines()[0] == "walk: 10.0 s simulated, no fall" and "warning" not in text


# -- the video's labels and options -------------------------------------------------------------------------
def test_frames_from_the_fall_on_carry_its_label_and_after_it_say_so():
    from fsmtool.report.video import frame_labels

    ts = _series(161)  # up to the fall at 0.8 s
    times = [0.0, 0.4, FALL_AT, 0.9, 1.5]
    labels = frame_labels(times, ts, ["lift, stance left", "reach, stance left", "lift, stance right",
                                      "reach, stance right"], A_FALL, after_fall=3)
    assert labels[0] == "t =  0.00 s  lift, stance left" and isinstance(labels[1], str)
    assert labels[2] == ("t =  0.80 s  lift, stance left", "FELL at 0.80 s: torso pitched forward")
    assert labels[3][0] == "t =  0.90 s  after the fall (motors off)" and labels[4][1] == labels[2][1]


@pytest.mark.parametrize(("text", "size"), [("640x480", (640, 480)), ("1920X1080", (1920, 1080)),
                                            ("64x48", (64, 48))])
def test_video_size_takes_even_sizes_in_bounds(text, size):
    from fsmtool.cli.simulate import video_size

    assert video_size(text) == size


@pytest.mark.parametrize(("text", "says"), [
    ("641x480", "width 641 px: an even number from 64 to 1920"),
    ("640x2000", "height 2000 px: an even number from 48 to 1080"),
    ("32x32", "width 32 px"), ("640", "expected WIDTHxHEIGHT"), ("-640x480", "expected WIDTHxHEIGHT"),
    ("99999999999x480", "expected WIDTHxHEIGHT"), ("axb", "expected WIDTHxHEIGHT")])
def test_video_size_refuses_what_it_cannot_render(text, says):
    from fsmtool.cli.simulate import video_size

    with pytest.raises(UsageError, match="--video-size") as error:
        video_size(text)
    assert says in str(error.value)


def test_video_size_without_video_is_a_usage_error(tmp_path):
    from fsmtool.cli.main import main

    stand = Path(__file__).resolve().parent.parent / "machines" / "stand.yaml"
    assert main(["simulate", str(stand), "--video-size", "640x480", "--out", str(tmp_path / "o")]) == 2
    assert not (tmp_path / "o").exists()


def test_push_arrows_point_along_the_push_and_stay_in_bounds():
    from fsmtool.report.scene import ARROW_LENGTH, arrow_ends

    tail, head = arrow_ends(np.array([1.0, 0.0, 1.0]), 300.0)
    assert head.tolist() == [1.0, 0.0, 1.0] and tail[0] < head[0] and tail[1:].tolist() == [0.0, 1.0]
    tail, head = arrow_ends(np.zeros(3), -1e6)
    assert tail[0] == ARROW_LENGTH[1]  # a huge push from the front: the longest arrow, from +x
    tail, _ = arrow_ends(np.zeros(3), 1.0)
    assert tail[0] == -ARROW_LENGTH[0]


def test_the_legs_are_coloured_on_a_copy_only():
    from fsmtool.body import load_body
    from fsmtool.report.colours import LEG, rgba
    from fsmtool.report.scene import leg_bodies, render_model

    body = load_body("biped2d")
    model, biped = body.model, body.biped
    before = model.geom_rgba.copy()
    shown = render_model(model, biped, 1920, 1080)
    assert np.array_equal(model.geom_rgba, before)  # the physics' model is untouched
    legs = leg_bodies(model, biped)
    assert set(legs["left"]).isdisjoint(legs["right"]) and biped.foot_bodies[0] in legs["left"]
    assert biped.root_body not in legs["left"] + legs["right"]
    for side, bodies in legs.items():
        geoms = np.flatnonzero(np.isin(shown.geom_bodyid, bodies))
        assert len(geoms) >= 3 and np.allclose(shown.geom_rgba[geoms], rgba(LEG[side]))
    assert shown.vis.global_.offwidth >= 1920 and shown.vis.global_.offheight >= 1080


def test_the_bands_say_which_leg_carries_in_the_legs_colours(tmp_path):
    import imageio.v3 as iio

    from fsmtool.report.colours import LEG

    written = {p.name: p for p in _plots(tmp_path, A_FALL)}
    image = iio.imread(written["joints.png"])[..., :3].astype(int)
    for side, colour in LEG.items():  # the strip along the top of every axes, solid in the leg's colour
        rgb = np.array([int(colour[i:i + 2], 16) for i in (1, 3, 5)])
        assert (np.abs(image - rgb).sum(axis=2) < 6).mean() > 0.002, side
