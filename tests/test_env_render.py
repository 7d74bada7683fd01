"""Headless video of an environment: a 2-second clip whose frames change and show the hull,
its actuators (ballast water, winch pay-outs), and two controllers side by side."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import floatenv  # noqa: F401
from floatenv.envs.scenarios import SPAR_HEAVEPLATE

FAST = replace(SPAR_HEAVEPLATE, warmup_seconds=0.5)


def _hull_pixels(frame: np.ndarray) -> int:
    """Pixels of the spar's orange hull (rgba 0.85 0.35 0.15) — the sea is blue."""
    r, g, b = (frame[..., i].astype(int) for i in range(3))
    return int(np.sum((r > 120) & (r > b + 60) & (r > g + 30)))


@pytest.fixture(scope="module")
def gl():
    from floatenv.rendering import check_gl

    try:
        check_gl()
    except RuntimeError as err:
        pytest.skip(str(err))


def test_two_second_clip_moves_and_shows_the_platform(tmp_path, gl):
    from floatenv.envs.video import render_env
    from floatenv.rendering import write_video

    frames, summary = render_env("floatenv/SparBallast-v0", seconds=2.0, fps=5, width=160,
                                 height=96, env_kwargs={"scenario": FAST})
    assert len(frames) == 10 and frames[0].shape == (96, 160, 3)
    diffs = [np.abs(a.astype(int) - b.astype(int)).mean()
             for a, b in zip(frames, frames[1:], strict=False)]
    assert min(diffs) > 0.05  # the sea moves in every frame
    assert all(_hull_pixels(f) > 30 for f in frames)
    path = write_video(frames, tmp_path / "clip.mp4", fps=5)
    assert path.stat().st_size > 1000


def test_two_controllers_side_by_side(gl):
    from floatenv.envs.video import render_env

    frames, summary = render_env("floatenv/SparBallast-v0", seconds=0.6, fps=5, width=128,
                                 height=72, policy="passive", compare="feedback",
                                 env_kwargs={"scenario": FAST})
    assert len(frames) == 3 and frames[0].shape == (72, 256, 3)  # twice the width
    assert summary["policy"] == "passive" and summary["compare"] == "feedback"
    assert [r["controller"] for r in summary["runs"]] == ["passive", "feedback"]
    left, right = frames[0][:, :128], frames[0][:, 128:]
    assert _hull_pixels(left) > 10 and _hull_pixels(right) > 10


def test_render_command_compares_two_controllers(tmp_path, gl, capsys):
    from PIL import Image

    from floatenv.cli import main

    out = tmp_path / "compare.gif"
    code = main(["render", "floatenv/SparBallast-v0", "--model", "spar_heaveplate",
                 "--policy", "passive", "--compare", "feedback", "--seed", "3", "--seconds",
                 "0.4", "--fps", "5", "--width", "120", "--height", "68", "--azimuth", "30",
                 "--elevation", "-30", "--out", str(out)])
    assert code == 0
    assert "wrote 2 frames (240×68" in capsys.readouterr().out
    with Image.open(out) as video:  # the file holds every frame, at twice the width
        assert video.n_frames == 2 and video.size == (240, 68)


def test_render_command_names_a_bad_controller(tmp_path, capsys):
    from floatenv.cli import main

    code = main(["render", "floatenv/SparBallast-v0", "--model", "spar_heaveplate",
                 "--compare", "bestfixed", "--seconds", "1", "--out", str(tmp_path / "a.mp4")])
    assert code == 2
    err = capsys.readouterr().err
    assert "--compare 'bestfixed'" in err and "best-fixed" in err


def test_ballast_water_and_winch_pay_out_are_drawn(gl):
    import gymnasium as gym

    from floatenv.rendering import (
        LINE_RGBA,
        WATER_RGBA,
        WINCH_COLOURS,
        SceneRenderer,
        winch_colour,
    )

    env = gym.make("floatenv/SparBallast-v0", model="spar_heaveplate", scenario=FAST,
                   render_mode="rgb_array", width=96, height=64).unwrapped
    try:
        env.reset(seed=1)
        renderer = env._renderer = SceneRenderer(env.sim, 96, 64, env=env)
        env.render()
        scene = renderer.view.scene
        water = [scene.geoms[k] for k in range(scene.ngeom)
                 if np.allclose(scene.geoms[k].rgba, WATER_RGBA)]
        assert len(water) == 2  # both tanks hold water
        levels = env.actuators.volumes / env.actuators.area
        np.testing.assert_allclose(sorted(2 * g.size[2] for g in water), sorted(levels),
                                   rtol=1e-5)
    finally:
        env.close()

    env = gym.make("floatenv/SparTension-v0", model="spar_heaveplate", scenario=FAST,
                   render_mode="rgb_array", width=96, height=64).unwrapped
    try:
        env.reset(seed=1)
        renderer = env._renderer = SceneRenderer(env.sim, 96, 64, env=env)
        env.step(np.array([1.0, -1.0, 0.0, 0.0], np.float32))
        env.render()
        act = env.actuators
        lines = renderer.lines
        assert act.offset[0] > 0 > act.offset[1]
        paid_out = lines.tendon_rgba[act.lines.tendon_ids[0]]
        hauled_in = lines.tendon_rgba[act.lines.tendon_ids[1]]
        np.testing.assert_allclose(paid_out, winch_colour(act.offset[0] / act.design.travel))
        design = WINCH_COLOURS[1]  # yellow; paid out towards green, hauled in towards red
        assert paid_out[0] < design[0] and hauled_in[1] < design[1]
        np.testing.assert_allclose(lines.tendon_rgba[act.lines.tendon_ids[2]][:3], design)
        assert not np.allclose(design, LINE_RGBA[:3])
    finally:
        env.close()


def test_cli_render_env_id_rejects_policy_for_model(tmp_path):
    from floatenv.cli import main

    code = main(["render", "spar_heaveplate", "--policy", "x.zip", "--seconds", "1",
                 "--out", str(tmp_path / "a.mp4")])
    assert code == 2


def test_time_lapse_takes_a_frame_every_speed_over_fps_seconds(gl):
    """--speed 4 at 5 fps: a frame every 0.8 s of simulated time, so 4 s give 5 frames; the
    control steps run cover the 4 s (0.2 s each on the FAST scenario)."""
    from floatenv.envs.video import render_env

    frames, summary = render_env("floatenv/SparBallast-v0", seconds=4.0, fps=5, width=96,
                                 height=64, env_kwargs={"scenario": FAST}, speed=4.0)
    assert len(frames) == 5
    assert summary["runs"][0]["control_steps"] >= 16
    with pytest.raises(ValueError, match="--speed must be in"):
        render_env("floatenv/SparBallast-v0", seconds=4.0, fps=5, speed=500.0)
