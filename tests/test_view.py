"""The live viewer's player, driven by a real run through run_batch's observer, with a fake window."""

from __future__ import annotations

from pathlib import Path

import pytest

from fsmtool.cli.view import BACKSPACE, SPACE, Closed, LivePlayer, Restart
from fsmtool.load import load_file
from fsmtool.sim.trial import simulate

WALK = Path(__file__).resolve().parents[1] / "machines" / "walk.yaml"
pytestmark = pytest.mark.physics


class FakeViewer:
    """What LivePlayer uses of mujoco.viewer's passive handle, recording what it was shown."""

    def __init__(self, close_after: int | None = None) -> None:
        self.texts: list[str] = []
        self.syncs = 0
        self.close_after = close_after

    def lock(self):
        import contextlib

        return contextlib.nullcontext()

    def set_texts(self, texts) -> None:
        self.texts.append(texts[3])

    def sync(self) -> None:
        self.syncs += 1

    def is_running(self) -> bool:
        return self.close_after is None or self.syncs < self.close_after


class FakeClock:
    """Simulated wall time: sleeping advances it, so pacing is observable without waiting."""

    def __init__(self) -> None:
        self.now = 0.0
        self.slept = 0.0

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.now += seconds
        self.slept += seconds


def player(viewer, clock, speed=1.0):
    import mujoco

    from fsmtool.body import load_body

    model = load_body("biped2d").biped.model
    labels = ["lift (stance left)", "reach (stance left)", "lift (stance right)", "reach (stance right)"]
    return LivePlayer(viewer, model, mujoco.MjData(model), labels, speed, clock=clock, sleep=clock.sleep)


def test_the_live_player_shows_the_current_state_at_real_time():
    viewer, clock = FakeViewer(), FakeClock()
    live = player(viewer, clock, speed=2.0)
    metrics = simulate(load_file(WALK), duration=1.0, observe=live).metrics
    assert 55 <= viewer.syncs <= 61  # 60 frames per simulated second
    assert clock.slept == pytest.approx(0.5, abs=0.05)  # twice real time: 1 s of motion in 0.5 s
    assert viewer.texts[0].endswith("lift (stance left)")
    # the label follows the FSM: the states of the timeline appear in order
    shown = [t.split(" s  ", 1)[1] for t in viewer.texts]
    changes = [s for i, s in enumerate(shown) if i == 0 or s != shown[i - 1]]
    played = [f"{e['state']} (stance {e['stance']})" for e in metrics["timeline"]]
    assert changes == played[:len(changes)] and len(changes) >= 3


def test_pause_holds_the_run_and_backspace_restarts_it():
    viewer, clock = FakeViewer(), FakeClock()
    live = player(viewer, clock)
    live.key(SPACE)
    live.key(BACKSPACE)  # pressed while paused: leaves the pause and restarts
    with pytest.raises(Restart):
        simulate(load_file(WALK), duration=0.5, observe=live)


def test_closing_the_window_stops_the_run():
    viewer, clock = FakeViewer(close_after=10), FakeClock()
    with pytest.raises(Closed):
        simulate(load_file(WALK), duration=2.0, observe=player(viewer, clock))
    assert viewer.syncs == 10
