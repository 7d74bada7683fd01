"""Headless rendering: clips that change and show the platform, the hull through the
translucent sea, the side panel, catenary lines along their sag, the camera options, the GL
back-end choice whatever the import order, and videos that really hold their frames."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

from floatenv.cli import main
from floatenv.models import build
from floatenv.simulation import Simulation
from floatenv.waves import SeaState

rendering = pytest.importorskip("floatenv.rendering")


def _gl_available() -> bool:
    try:
        rendering.check_gl()
    except RuntimeError:
        return False
    return True


needs_gl = pytest.mark.skipif(not _gl_available(), reason="no OpenGL back end (EGL/OSMesa)")


def _frame(sim: Simulation, width: int, height: int, **options) -> np.ndarray:
    scene = rendering.SceneRenderer(sim, width, height, **options)
    try:
        return scene.render().astype(int)
    finally:
        scene.close()


@needs_gl
def test_two_second_clip_changes_and_shows_the_platform():
    built = build("spar_heaveplate")
    sea = SeaState.regular(height=0.06, period=1.5, depth=built.depth)
    sim = Simulation(built, sea=sea, ramp_time=0.5)
    try:
        frames = rendering.render_frames(sim, 2.0, fps=5, width=160, height=96)
    finally:
        sim.close()
    assert len(frames) == 10 and frames[0].shape == (96, 160, 3)
    # the sea moves and the platform heaves: successive frames differ
    diffs = [np.abs(a.astype(int) - b.astype(int)).mean()
             for a, b in zip(frames[:-1], frames[1:], strict=True)]
    assert min(diffs) > 0.05
    # the hull's orange (material rgba 0.85 0.35 0.15) is on screen
    img = frames[-1].astype(int)
    orange = (img[..., 0] > 120) & (img[..., 0] > 2 * img[..., 2]) & (img[..., 1] < img[..., 0])
    assert orange.sum() > 20


@needs_gl
def test_hull_shows_through_the_sea(monkeypatch):
    """The pixels the spar's hull changes, with the translucent sea and with an opaque sea of
    the same colour: through the translucent one the submerged column shows too."""
    sim = Simulation(build("spar_heaveplate"))
    model = sim.model
    hull = np.flatnonzero(model.geom_bodyid == sim.body_id)
    view = {"elevation": -35.0, "panel": False}

    def hull_pixels() -> np.ndarray:
        with_hull = _frame(sim, 96, 64, **view)
        model.geom_group[hull] = 5  # a group the renderer does not show
        try:
            without = _frame(sim, 96, 64, **view)
        finally:
            model.geom_group[hull] = 0
        return np.abs(with_hull - without).max(axis=-1) > 12

    try:
        seen = hull_pixels()
        monkeypatch.setattr(rendering, "SEA_RGBA",
                            np.array([*rendering.SEA_RGBA[:3], 1.0], dtype=np.float32))
        above_water = hull_pixels()
    finally:
        sim.close()
    assert above_water.sum() > 10  # the freeboard
    # below the surface: the hull's pixels an opaque sea hides (the column is 90 % under water)
    assert (seen & ~above_water).sum() > 2 * above_water.sum()


@needs_gl
def test_panel_traces_heave_and_pitch():
    built = build("spar_heaveplate")
    sea = SeaState.regular(height=0.06, period=1.5, depth=built.depth)
    sim = Simulation(built, sea=sea, ramp_time=0.2)
    try:
        frames = rendering.render_frames(sim, 1.0, fps=8, width=240, height=96, panel=True)
        plain = rendering.render_frames(sim, 0.25, fps=8, width=240, height=96, panel=False)
    finally:
        sim.close()
    assert frames[-1].shape == plain[-1].shape == (96, 240, 3)
    panel = frames[-1][:, -100:].astype(int)  # 30 % of the width, at least 100 px
    background = np.all(np.abs(panel - rendering.PANEL_BACKGROUND) < 6, axis=-1)
    assert background.mean() > 0.4
    for key in ("heave", "pitch", "eta"):
        colour = np.array(rendering.TRACE_COLOURS[key])
        assert np.all(np.abs(panel - colour) < 40, axis=-1).sum() > 5, key
    side = plain[-1][:, -100:].astype(int)
    assert np.all(np.abs(side - rendering.PANEL_BACKGROUND) < 6, axis=-1).mean() < 0.1


def test_panel_draws_without_opengl():
    panel = rendering.Panel(120, 90, seconds=2.0, title="test", actions=2)
    for k in range(20):
        t = 0.1 * k
        panel.sample(t, 0.01 * np.sin(t), 2.0 * np.cos(t), 0.03 * np.sin(t + 1),
                     np.array([np.sin(t), -0.5]))
    image = panel.draw()
    assert image.shape == (90, 120, 3) and image.dtype == np.uint8
    assert panel.scales["heave"] == pytest.approx(0.01) and panel.scales["pitch"] == 2.0
    panel.sample(0.0, 0.0, 0.0, 0.0)  # time going back: a new episode starts the traces
    assert len(panel.times) == 1


@needs_gl
def test_catenary_line_is_drawn_along_its_sag(monkeypatch):
    """OC4 semi, seen from under water across line 1: the catenary's pixels, not its
    chord's, carry the line colour (the chord runs through open water above the sag)."""
    monkeypatch.setattr(rendering, "LINE_RGBA", np.array([1.0, 0.0, 1.0, 1.0], np.float32))
    sim = Simulation(build("oc4_semi"))
    view = {"camera_distance": 1400.0, "azimuth": 90.0, "elevation": 8.0, "panel": False}

    def magenta(img: np.ndarray) -> np.ndarray:
        r, g, b = img[..., 0], img[..., 1], img[..., 2]
        return (r > 120) & (b > 120) & (g < 0.6 * np.minimum(r, b))

    try:
        curved = magenta(_frame(sim, 200, 120, **view))
        solved = rendering._MooringLines.catenary_profiles

        def chords(self):
            return [np.linspace(p[0], p[-1], len(p)) for p in solved(self)]

        monkeypatch.setattr(rendering._MooringLines, "catenary_profiles", chords)
        straight = magenta(_frame(sim, 200, 120, **view))
    finally:
        sim.close()
    assert curved.sum() > 40 and straight.sum() > 40
    # most of the chord is not line-coloured where the line sags below it
    assert (straight & ~curved).sum() > 0.6 * straight.sum()


def test_catenary_profiles_reach_from_anchor_to_fairlead():
    sim = Simulation(build("oc4_semi"))
    try:
        lines = rendering._MooringLines(sim)
        profiles = lines.catenary_profiles()
        term = sim.term("catenary")
        for i, pts in enumerate(profiles):
            np.testing.assert_allclose(pts[0], term.anchors(sim.data)[i], atol=1e-6)
            np.testing.assert_allclose(pts[-1], sim.data.site_xpos[term.site_ids[i]],
                                       atol=1e-3)
            chord = np.linspace(pts[0], pts[-1], len(pts))
            assert np.min(pts[:, 2] - chord[:, 2]) < -20.0  # sags well below the chord
    finally:
        sim.close()


@pytest.mark.parametrize(("option", "value", "message"), [
    ("camera_distance", -1.0, r"--camera-distance must be in \[0.001, 1e\+06\] m"),
    ("camera_distance", float("nan"), "--camera-distance"),
    ("azimuth", 400.0, r"--azimuth must be in \[-360, 360\] deg, got 400"),
    ("elevation", -95.0, r"--elevation must be in \[-90, 90\] deg, got -95"),
    ("elevation", "high", "--elevation"),
])
def test_camera_options_are_validated(option, value, message):
    sim = Simulation(build("spar_heaveplate"))
    try:
        with pytest.raises(ValueError, match=message):
            rendering.SceneRenderer(sim, 64, 48, **{option: value})
    finally:
        sim.close()


def test_render_command_rejects_bad_camera_options(tmp_path, capsys):
    code = main(["render", "spar_heaveplate", "--elevation", "100", "--seconds", "1",
                 "--out", str(tmp_path / "a.mp4")])
    assert code == 2
    assert "--elevation must be in [-90, 90] deg" in capsys.readouterr().err
    assert not (tmp_path / "a.mp4").exists()


def test_render_rejects_bad_sizes():
    built = build("spar_heaveplate")
    sim = Simulation(built)
    try:
        with pytest.raises(ValueError, match="--width and --height"):
            rendering.render_frames(sim, 1.0, width=4, height=4)
        with pytest.raises(ValueError, match="--seconds"):
            rendering.render_frames(sim, -1.0)
    finally:
        sim.close()


@needs_gl
def test_render_command_writes_a_video(tmp_path):
    out = tmp_path / "clip.gif"
    assert main(["render", "spar_heaveplate", "--sea", "regular", "--wave-height", "0.04",
                 "--wave-period", "1.5", "--seconds", "1", "--fps", "4", "--width", "96",
                 "--height", "64", "--out", str(out)]) == 0
    assert out.stat().st_size > 1000


@pytest.mark.parametrize("suffix", [".gif", ".mp4"])
def test_written_video_holds_every_frame(tmp_path, suffix):
    rng = np.random.default_rng(0)
    frames = [rng.integers(0, 255, (33, 47, 3), dtype=np.uint8) for _ in range(7)]
    path = rendering.write_video(frames, tmp_path / f"clip{suffix}", fps=5)
    assert rendering._count_frames(path) == 7  # odd sizes are padded for H.264


def test_encoder_failure_is_an_error_with_its_message(tmp_path, capsys, monkeypatch):
    """The render command exits 2 with the encoder's message, never reports success, and
    leaves no file, when the encoder fails (here: ffmpeg cannot open the output)."""
    import imageio.v2 as imageio

    def failing(path, frames, **kwargs):
        with open(path, "wb") as fh:  # a partial file, as a crashed encoder leaves
            fh.write(b"\0" * 10)
        raise OSError("[Errno 32] Broken pipe\n\nFFMPEG STDERR OUTPUT:\nError opening output "
                      "file: No space left on device")

    monkeypatch.setattr(imageio, "mimsave", failing)
    monkeypatch.setattr(rendering, "render_frames",
                        lambda *a, **k: [np.zeros((16, 16, 3), np.uint8)] * 3)
    out = tmp_path / "clip.mp4"
    code = main(["render", "spar_heaveplate", "--seconds", "0.2", "--out", str(out)])
    captured = capsys.readouterr()
    assert code == 2
    assert "No space left on device" in captured.err and "could not write" in captured.err
    assert "wrote" not in captured.out
    assert not out.exists()


def test_real_encoder_failure_is_reported(tmp_path):
    frames = [np.zeros((16, 16, 3), np.uint8)] * 3
    with pytest.raises(rendering.RenderingError, match="wrote no file|could not write"):
        rendering.write_video(frames, "/proc/floatenv-cannot-write-here.mp4")


def test_unknown_video_suffix_is_rejected(tmp_path, capsys):
    assert main(["render", "spar_heaveplate", "--out", str(tmp_path / "clip.avi")]) == 2
    assert "--out must end in .mp4" in capsys.readouterr().err


def test_gl_disabled_gives_a_clear_error(monkeypatch):
    monkeypatch.setattr(rendering, "_GL", None)
    monkeypatch.setenv("MUJOCO_GL", "off")
    with pytest.raises(rendering.RenderingError, match="MUJOCO_GL=off disables OpenGL"):
        rendering.check_gl()
    monkeypatch.setenv("MUJOCO_GL", "vulkan")
    with pytest.raises(RuntimeError, match="not an OpenGL back end.*egl, osmesa or glfw"):
        rendering.check_gl()


@needs_gl
def test_rendering_works_when_mujoco_was_imported_first(tmp_path):
    """mujoco imported before floatenv, no MUJOCO_GL, no display: mujoco's own choice is GLFW
    (which fails headless); floatenv still renders with EGL."""
    if os.environ.get("DISPLAY"):
        pytest.skip("a display is available")
    code = (
        "import mujoco\n"
        "from mujoco.rendering.classic import gl_context\n"
        "assert 'glfw' in gl_context.GLContext.__module__\n"
        "import floatenv\n"
        "from floatenv.models import build\n"
        "from floatenv.rendering import SceneRenderer\n"
        "from floatenv.simulation import Simulation\n"
        "sim = Simulation(build('spar_heaveplate'))\n"
        "r = SceneRenderer(sim, 32, 24)\n"
        "print(r.render().shape)\n"
        "r.close()\n"
    )
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "DISPLAY",
                                                            "PYOPENGL_PLATFORM")}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "(24, 32, 3)" in out.stdout


def test_label_of_a_superposed_sea_gives_its_hs():
    """A v1 episode's sea is a superposition of components (kind "components"): the overlay
    shows Hs = 4 √m0 of it, not "still water"."""
    import gymnasium as gym

    import floatenv.envs  # noqa: F401
    from floatenv.rendering import _label

    env = gym.make("floatenv/SemiBallast-v1").unwrapped
    env.reset(seed=1_000_000_003)
    label = _label(env.sim)
    hs = float(label.split("Hs ")[1].split(" m")[0])
    assert hs == pytest.approx(env.current_hs(), rel=0.01) and hs > 0
    env.close()
