"""Headless rendering with MuJoCo's own renderer: the platform, its mooring, its actuators and
the moving sea, beside a panel of the motions.

MuJoCo draws the MJCF bodies (hull, heave plates, sea bed).  Each frame's scene then gets:

* the **free surface**, which MJCF cannot hold: a grid of triangles at the local wave elevation,
  semi-transparent (:data:`SEA_RGBA`), so the hull below the waterline, the heave plates, the
  ballast tanks, the lines under water and the sea bed show through it; fine cells around the
  platform, cells growing geometrically out towards the horizon (where the waves fade out);
* the **mooring lines** along their shapes, as lines a few pixels wide: tendon lines (taut or
  slack) and the segments of lumped-mass lines (:mod:`floatenv.mooring.lumped`, whose nodes are
  MuJoCo bodies) along their tendon paths, quasi-static catenary lines
  (:mod:`floatenv.mooring.quasistatic`) along the elastic catenary solved for the current
  fairlead–anchor spans and turned into the line's vertical plane;
* the **actuators** of an environment (``env=``): ballast tanks as translucent cylinders in the
  hull frame with the water at its level (the hull is then drawn translucent below the
  waterline), and each winch's pay-out as the colour of its line (red hauled in … yellow
  design length … green paid out, over the winch travel).

A camera follows the platform horizontally (distance, azimuth and elevation can be given; the
default distance fits the platform's bounding box), a text overlay gives the time and the sea
state, and a side panel (:class:`Panel`) traces heave [m], pitch [deg] and the actions.

Off screen, MuJoCo needs an OpenGL back end.  The one to use is decided here, not when mujoco
was imported: ``MUJOCO_GL`` if it names one (``egl``, ``osmesa``, ``glfw``), else GLFW with a
display and EGL (then OSMesa) without one; :func:`check_gl` raises :class:`RenderingError`
naming what is missing.  On a software renderer (Mesa llvmpipe) shadows, reflections and
multisampling cost most of the time, so they are off: ≈ 30 frames/s at 480×270 for
``spar_heaveplate`` with its simulation on 2 shared cores (≈ 25 ms a frame to draw).
"""

from __future__ import annotations

import functools
import math
import os
from pathlib import Path

import mujoco
import numpy as np

from floatenv.forcemodel import ramp as sim_ramp
from floatenv.simulation import Simulation

#: colour and opacity of the free surface (what lies below shows through it)
SEA_RGBA = np.array([0.10, 0.38, 0.55, 0.36], dtype=np.float32)
#: self-illumination of the surface seen at grazing angles (× (1 − cos) of the view angle):
#: the light grazes it towards the horizon (MuJoCo's renderer reflects no sky), where it would
#: otherwise turn black
SEA_EMISSION = 0.5
#: mooring lines without a winch
LINE_RGBA = np.array([0.95, 0.88, 0.55, 1.0], dtype=np.float32)
#: ballast tank walls and their water
TANK_RGBA = np.array([0.90, 0.90, 0.95, 0.22], dtype=np.float32)
WATER_RGBA = np.array([0.10, 0.55, 1.00, 0.90], dtype=np.float32)
#: opacity of the hull below and above the waterline while ballast tanks are drawn inside it
HULL_ALPHA_WITH_TANKS = 0.45
HULL_ALPHA_ABOVE_WATER = 1.0
#: winch colours: hauled in (−travel), design length, paid out (+travel)
WINCH_COLOURS = np.array([[0.90, 0.12, 0.10], [0.98, 0.85, 0.20], [0.15, 0.80, 0.30]])

DISTANCE_RANGE = (1e-3, 1e6)  # m
AZIMUTH_RANGE = (-360.0, 360.0)  # deg
ELEVATION_RANGE = (-90.0, 90.0)  # deg
DEFAULT_AZIMUTH = 120.0  # deg
DEFAULT_ELEVATION = -25.0  # deg (negative: looking down)
VIDEO_SUFFIXES = (".mp4", ".m4v", ".mov", ".gif")

_DISABLED = ("disable", "disabled", "off", "false", "0")
_DEFAULT_GL = ("", "enable", "enabled", "on", "true", "1")


class RenderingError(RuntimeError):
    """No OpenGL back end could render, or the video could not be written."""


# ------------------------------------------------------------------------------ OpenGL
_GL: tuple[str, type] | None = None


def _gl_candidates() -> list[str]:
    """Back ends to try, in order: ``MUJOCO_GL``'s, else GLFW with a display, EGL, OSMesa."""
    requested = os.environ.get("MUJOCO_GL", "").strip().lower()
    if requested in _DISABLED:
        raise RenderingError(f"MUJOCO_GL={requested} disables OpenGL: unset it or set "
                             f"MUJOCO_GL=egl (or osmesa) to render")
    if requested in ("egl", "osmesa"):
        return [requested]
    if requested in ("glfw", "glx"):
        return ["glfw"]
    if requested not in _DEFAULT_GL:
        raise RenderingError(f"MUJOCO_GL={requested!r} is not an OpenGL back end for headless "
                             f"rendering: use egl, osmesa or glfw (with a display)")
    return ["glfw", "egl", "osmesa"] if os.environ.get("DISPLAY") else ["egl", "osmesa"]


def _context_class(name: str) -> type:
    # imported here, not through mujoco's own choice (made when mujoco was first imported,
    # possibly before floatenv could select EGL)
    if name == "egl":
        from mujoco.egl import GLContext
    elif name == "osmesa":
        from mujoco.osmesa import GLContext
    else:
        from mujoco.glfw import GLContext
    return GLContext


def check_gl() -> str:
    """The OpenGL back end rendering uses ("egl", "osmesa" or "glfw"), after creating a test
    context once; :class:`RenderingError` (a RuntimeError) naming what is missing otherwise."""
    global _GL
    if _GL is not None:
        return _GL[0]
    errors = []
    for name in _gl_candidates():
        try:
            cls = _context_class(name)
            ctx = cls(8, 8)
            try:
                ctx.make_current()
            finally:
                ctx.free()
        except Exception as err:  # the back ends raise many types (ImportError, GLError, …)
            errors.append(f"{name}: {type(err).__name__}: {' '.join(str(err).split())}")
            continue
        _GL = (name, cls)
        return name
    raise RenderingError(
        f"no OpenGL back end for headless rendering (MUJOCO_GL="
        f"{os.environ.get('MUJOCO_GL', 'unset')}, DISPLAY={os.environ.get('DISPLAY', 'unset')}):"
        f" install EGL (libegl1 with Mesa or a GPU driver) or OSMesa (libosmesa6) and set "
        f"MUJOCO_GL=egl or MUJOCO_GL=osmesa; tried {'; '.join(errors)}")


class _GLView:
    """An off-screen OpenGL context, MuJoCo's render context and a scene of ``max_geom``."""

    def __init__(self, model: mujoco.MjModel, width: int, height: int, max_geom: int) -> None:
        check_gl()
        assert _GL is not None
        self.gl = _GL[1](width, height)
        self.gl.make_current()
        vis = model.vis
        saved = (vis.global_.offwidth, vis.global_.offheight, vis.quality.offsamples,
                 vis.quality.shadowsize, vis.quality.numslices, vis.quality.numstacks)
        try:  # the context's buffers and built-in meshes; the model is left as it was
            vis.global_.offwidth, vis.global_.offheight = width, height
            vis.quality.offsamples = 0  # multisampling: ×3 the time on a software renderer
            vis.quality.shadowsize = 0
            vis.quality.numslices = min(vis.quality.numslices, 24)
            vis.quality.numstacks = min(vis.quality.numstacks, 12)
            self.context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        except Exception as err:
            self.gl.free()
            raise RenderingError(f"OpenGL ({_GL[0]}) could not make MuJoCo's render context "
                                 f"of {width}×{height} px: {err}") from err
        finally:
            (vis.global_.offwidth, vis.global_.offheight, vis.quality.offsamples,
             vis.quality.shadowsize, vis.quality.numslices, vis.quality.numstacks) = saved
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self.context)
        self.scene = mujoco.MjvScene(model, maxgeom=max_geom)
        flags = self.scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0  # ×5 the time on a software renderer
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        self.rect = mujoco.MjrRect(0, 0, width, height)
        self.rgb = np.empty((height, width, 3), dtype=np.uint8)

    def render(self) -> np.ndarray:
        """The scene as an RGB image (H, W, 3), top row first (a new array)."""
        self.gl.make_current()
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self.context)
        mujoco.mjr_render(self.rect, self.scene, self.context)
        mujoco.mjr_readPixels(self.rgb, None, self.rect, self.context)
        return self.rgb[::-1].copy()

    def close(self) -> None:
        if self.gl is None:
            return
        self.gl.make_current()
        self.context.free()
        self.gl.free()
        self.gl = None


# ------------------------------------------------------------------------------ options
def _number(name: str, value, low: float, high: float, unit: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not low <= number <= high:
        raise ValueError(f"{name} must be in [{low:g}, {high:g}] {unit}, got {value!r}")
    return number


def check_camera(distance: float | None = None, azimuth: float | None = None,
                 elevation: float | None = None) -> tuple[float | None, float, float]:
    """Validated camera distance [m] (None: fit the platform), azimuth and elevation [deg]
    (negative elevation looks down); ValueError names the option and its range."""
    if distance is not None:
        distance = _number("--camera-distance", distance, *DISTANCE_RANGE, "m")
    az = DEFAULT_AZIMUTH if azimuth is None else _number("--azimuth", azimuth, *AZIMUTH_RANGE,
                                                          "deg")
    el = DEFAULT_ELEVATION if elevation is None else _number("--elevation", elevation,
                                                              *ELEVATION_RANGE, "deg")
    return distance, az, el


def check_video_path(path: str | Path) -> Path:
    """``path`` if its suffix is one the encoder writes (.mp4, .m4v, .mov, .gif)."""
    path = Path(path)
    if path.suffix.lower() not in VIDEO_SUFFIXES:
        raise ValueError(f"--out must end in {', '.join(VIDEO_SUFFIXES)}, got {str(path)!r}")
    if path.is_dir():
        raise ValueError(f"--out {str(path)!r} is a directory")
    return path


# --------------------------------------------------------------------------- platform
def _platform_bodies(model: mujoco.MjModel, body: int) -> np.ndarray:
    """Mask of the bodies of the platform (the tree of ``body``)."""
    return model.body_rootid == model.body_rootid[body]


def _platform_box(model: mujoco.MjModel, data: mujoco.MjData,
                  body: int) -> tuple[np.ndarray, np.ndarray]:
    """World bounding box (low, high corners) [m] of the platform's geoms."""
    bodies = _platform_bodies(model, body)
    geoms = [g for g in range(model.ngeom) if bodies[model.geom_bodyid[g]]
             and model.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE]
    if not geoms:
        p = data.xpos[body]
        return p - 1.0, p + 1.0
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)
    points = []
    for g in geoms:
        aabb = model.geom_aabb[g]
        local = aabb[:3] + signs * aabb[3:]
        points.append(data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T)
    pts = np.concatenate(points)
    return pts.min(axis=0), pts.max(axis=0)


# ------------------------------------------------------------------------------- sea
def _grid_axis(half: float, far: float, n_fine: int, n_out: int) -> np.ndarray:
    """Vertex coordinates [m] about 0: ``n_fine`` equal cells over [−half, half], then
    ``n_out`` cells on each side growing geometrically out to ±far."""
    fine = np.linspace(-half, half, n_fine + 1)
    h = 2 * half / n_fine
    if n_out == 0 or far <= half + h:
        return fine
    # ratio g with h (g + g² + … + g^n) = far − half
    lo, hi = 1.0, 1e4
    for _ in range(80):
        g = 0.5 * (lo + hi)
        total = h * g * (g**n_out - 1) / (g - 1) if g > 1 else h * n_out
        lo, hi = (g, hi) if total < far - half else (lo, g)
    steps = h * g ** np.arange(1, n_out + 1)
    outer = half + np.cumsum(steps)
    return np.concatenate([-outer[::-1], fine, outer])


class _SeaSurface:
    """The free surface as triangles around a moving centre (the platform)."""

    def __init__(self, half: float, far: float, n_fine: int, n_out: int = 4) -> None:
        self.u = _grid_axis(half, far, n_fine, n_out)
        self.fade = (np.abs(self.u) <= half * (1 + 1e-9)).astype(float)
        n = len(self.u) - 1
        self.n_triangles = 2 * n * n
        self.size = np.ones(3)

    def add(self, scene: mujoco.MjvScene, sim: Simulation, centre: np.ndarray,
            eye: np.ndarray) -> None:
        t = sim.data.time
        x = centre[0] + self.u
        y = centre[1] + self.u
        gx, gy = np.meshgrid(x, y, indexing="ij")
        eta = sim_ramp(t, sim.ramp_time) * sim.sea.elevation(gx.ravel(), gy.ravel(), t)
        eta = eta.reshape(gx.shape) * np.outer(self.fade, self.fade)
        p = np.stack([gx, gy, eta], axis=-1)
        p00, p10 = p[:-1, :-1].reshape(-1, 3), p[1:, :-1].reshape(-1, 3)
        p11, p01 = p[1:, 1:].reshape(-1, 3), p[:-1, 1:].reshape(-1, 3)
        # counter-clockwise seen from above: MuJoCo culls the back faces
        first = np.concatenate([p00, p00])
        a = np.concatenate([p10, p11]) - first
        b = np.concatenate([p11, p01]) - first
        if eye[2] < 0.0:  # camera under water: the faces turn down
            a, b = b, a
        normal = np.cross(a, b)
        normal /= np.linalg.norm(normal, axis=1, keepdims=True)
        mats = np.stack([a, b, normal], axis=-1).reshape(-1, 9)  # columns: edges, normal
        # Fresnel-like: clear looking down, opaque at grazing angles (towards the horizon)
        view = eye - (first + (a + b) / 3)
        cos = np.abs(np.einsum("ij,ij->i", view, normal)) / np.maximum(
            np.linalg.norm(view, axis=1), 1e-12)
        rgba = np.empty((len(first), 4), dtype=np.float32)
        rgba[:, :3] = SEA_RGBA[:3]
        rgba[:, 3] = SEA_RGBA[3] + (1.0 - SEA_RGBA[3]) * (1.0 - cos) ** 4
        _add_geoms(scene, mujoco.mjtGeom.mjGEOM_TRIANGLE, self.size, first, mats, rgba,
                   SEA_EMISSION * (1.0 - cos))


def _add_geoms(scene: mujoco.MjvScene, kind: int, size: np.ndarray, pos: np.ndarray,
               mats: np.ndarray, rgba: np.ndarray, emission: np.ndarray) -> None:
    """Append one decor geom per row of ``pos``/``mats``/``rgba``/``emission`` (as many as
    the scene holds)."""
    start = scene.ngeom
    n = min(len(pos), scene.maxgeom - start)
    geoms = scene.geoms
    init = mujoco.mjv_initGeom
    glow = emission.tolist()
    for k in range(n):
        g = geoms[start + k]
        init(g, kind, size, pos[k], mats[k], rgba[k])
        g.emission = glow[k]
    scene.ngeom = start + n


def _add_polyline(scene: mujoco.MjvScene, points: np.ndarray, width: float,
                  rgba: np.ndarray) -> None:
    """Append a polyline of pixel ``width`` through ``points`` (P, 3)."""
    geoms = scene.geoms
    zero = np.zeros(3)
    eye = np.eye(3).ravel()
    for k in range(len(points) - 1):
        if scene.ngeom >= scene.maxgeom:
            return
        g = geoms[scene.ngeom]
        mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_LINE, zero, zero, eye, rgba)
        mujoco.mjv_connector(g, mujoco.mjtGeom.mjGEOM_LINE, width, points[k], points[k + 1])
        scene.ngeom += 1


# ----------------------------------------------------------------------------- lines
def winch_colour(fraction: float) -> np.ndarray:
    """RGBA of a line paid out by ``fraction`` of the winch travel (−1 hauled in … +1)."""
    f = float(np.clip(fraction, -1.0, 1.0))
    lo, hi = (WINCH_COLOURS[1], WINCH_COLOURS[2]) if f >= 0 else (WINCH_COLOURS[1],
                                                                   WINCH_COLOURS[0])
    rgb = lo + abs(f) * (hi - lo)
    return np.array([*rgb, 1.0], dtype=np.float32)


class _MooringLines:
    """Every mooring line of a simulation along its shape (module docstring)."""

    def __init__(self, sim: Simulation, env=None, points: int = 25) -> None:
        model = sim.model
        self.sim = sim
        self.points = points
        # tendon paths through sites (tendon lines and lumped-mass segments)
        self.tendon_sites: list[np.ndarray] = []
        for t in range(model.ntendon):
            adr, num = model.tendon_adr[t], model.tendon_num[t]
            types = model.wrap_type[adr:adr + num]
            if np.all(types == mujoco.mjtWrap.mjWRAP_SITE):
                self.tendon_sites.append(model.wrap_objid[adr:adr + num].copy())
            else:
                self.tendon_sites.append(np.empty(0, int))  # drawn from data.wrap_xpos
        self.tendon_rgba = [LINE_RGBA] * model.ntendon
        self.catenary = sim.term("catenary")
        n_cat = len(self.catenary.lines) if self.catenary is not None else 0
        self.catenary_rgba = [LINE_RGBA] * n_cat
        self._variants: dict[tuple[int, float], object] = {}
        self._guess: list[tuple[float, float] | None] = [None] * n_cat
        self.winches = None
        act = getattr(env, "actuators", None) if env is not None else None
        if act is not None and hasattr(act, "offset") and hasattr(act, "lines"):
            self.winches = act

    @property
    def n_segments(self) -> int:
        n = sum(max(len(s) - 1, 1) for s in self.tendon_sites)
        return n + len(self.catenary_rgba) * (self.points - 1)

    def _colours(self) -> None:
        act = self.winches
        if act is None:
            return
        travel = float(act.design.travel)
        k = len(act.lines.tendon_ids)
        for i, offset in enumerate(act.offset):
            rgba = winch_colour(offset / travel)
            if i < k:
                self.tendon_rgba[act.lines.tendon_ids[i]] = rgba
            else:
                self.catenary_rgba[i - k] = rgba

    def _catenary_line(self, i: int, top: float):
        from dataclasses import replace

        line = self.catenary.lines[i]
        if abs(top - line.segments[-1].length) < 1e-12:
            return line
        key = (i, round(top, 9))
        if key not in self._variants:
            if len(self._variants) > 256:
                self._variants.clear()
            self._variants[key] = replace(line, segments=line.segments[:-1] + (
                replace(line.segments[-1], length=top),))
        return self._variants[key]

    def catenary_profiles(self) -> list[np.ndarray]:
        """(P, 3) world points of each catenary line, anchor to fairlead, solved for the
        current fairlead and anchor positions (the chord where the solver fails)."""
        term = self.catenary
        if term is None:
            return []
        data = self.sim.data
        span, height, unit = term.spans(data)
        anchors = term.anchors(data)
        fair = data.site_xpos[term.site_ids]
        h_last = term.output(data, "horizontal")
        v_last = term.output(data, "vertical")
        out = []
        for i in range(len(term.lines)):
            guess = self._guess[i]
            if guess is None and h_last[i] > 0:
                guess = (float(h_last[i]), float(v_last[i]))
            try:
                line = self._catenary_line(i, term.top_length(i, data))
                result = line.solve(float(span[i]), float(height[i]), guess)
                self._guess[i] = (result.H, result.V_fairlead)
                x, z = result.profile(self.points)
                x, z = np.asarray(x), np.asarray(z)
                if len(x) != self.points:  # multi-segment: n per segment
                    s = np.linspace(0, len(x) - 1, self.points)
                    x = np.interp(s, np.arange(len(x)), x)
                    z = np.interp(s, np.arange(len(z)), z)
                back = -unit[i]  # horizontal, anchor → fairlead
                pts = anchors[i] + np.outer(x, back) + np.outer(z, [0.0, 0.0, 1.0])
            except ValueError:  # no catenary for this span (the force term raises too)
                self._guess[i] = None
                pts = np.linspace(anchors[i], fair[i], self.points)
            out.append(pts)
        return out

    def add(self, scene: mujoco.MjvScene, width: float, lift: float) -> None:
        """Append every line; points on the sea bed are drawn ``lift`` [m] above it (a line
        drawn in the bed's plane would flicker in and out of it)."""
        self._colours()
        data = self.sim.data
        bed = -float(self.sim.built.depth) + lift
        for t, sites in enumerate(self.tendon_sites):
            if len(sites):
                pts = data.site_xpos[sites]
            else:
                adr, num = data.ten_wrapadr[t], data.ten_wrapnum[t]
                pts = data.wrap_xpos[adr:adr + num]
            pts = pts.copy()
            np.maximum(pts[:, 2], bed, out=pts[:, 2])
            _add_polyline(scene, pts, width, self.tendon_rgba[t])
        for pts, rgba in zip(self.catenary_profiles(), self.catenary_rgba, strict=True):
            np.maximum(pts[:, 2], bed, out=pts[:, 2])
            _add_polyline(scene, pts, width, rgba)


# ---------------------------------------------------------------------------- ballast
class _Tanks:
    """Ballast tanks in the hull frame: the wall and the water up to its level."""

    def __init__(self, sim: Simulation, act) -> None:
        self.sim = sim
        self.act = act
        self.height = act.capacity / act.area

    @staticmethod
    def applies(env) -> bool:
        act = getattr(env, "actuators", None)
        return all(hasattr(act, k) for k in ("axis", "area", "capacity", "radius", "volumes"))

    def add(self, scene: mujoco.MjvScene) -> None:
        data = self.sim.data
        b = self.sim.body_id
        rot = data.xmat[b].reshape(3, 3)
        origin = data.xpos[b]
        act = self.act
        level = np.clip(act.volumes / act.area, 0.0, self.height)
        mat = rot.ravel()
        for i in range(len(level)):
            if scene.ngeom + 2 > scene.maxgeom:
                return
            r = float(act.radius[i])
            axis = act.axis[i]
            if level[i] > 1e-9:
                centre = origin + rot @ (axis + [0.0, 0.0, level[i] / 2])
                g = scene.geoms[scene.ngeom]
                mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CYLINDER,
                                    np.array([0.97 * r, level[i] / 2, 0.0]), centre, mat,
                                    WATER_RGBA)
                g.emission = 0.6  # lit from within: it shows through the hull and the sea
                scene.ngeom += 1
            centre = origin + rot @ (axis + [0.0, 0.0, self.height[i] / 2])
            g = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CYLINDER,
                                np.array([r, self.height[i] / 2, 0.0]), centre, mat, TANK_RGBA)
            g.emission = 0.3
            scene.ngeom += 1


# ------------------------------------------------------------------------------ panel
PANEL_BACKGROUND = (16, 20, 28)
_AXIS = (90, 96, 110)
_TEXT = (225, 228, 235)
_PEER = (120, 124, 134)
TRACE_COLOURS = {"heave": (255, 165, 60), "eta": (90, 160, 255), "pitch": (120, 220, 130)}
_ACTION_COLOURS = [(255, 110, 110), (110, 200, 255), (255, 215, 90), (190, 140, 255),
                   (120, 230, 160), (255, 150, 220)]


def _nice_ceiling(value: float) -> float:
    """The smallest of 1, 2, 5 × 10^k that is ≥ ``value`` (> 0)."""
    exp = math.floor(math.log10(value))
    for m in (1.0, 2.0, 5.0, 10.0):
        if m * 10**exp >= value * (1 - 1e-9):
            return m * 10**exp
    return 10.0 ** (exp + 1)


@functools.lru_cache(maxsize=8)
def _font(size: int):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1: a fixed bitmap font
        return ImageFont.load_default()


class Panel:
    """Side panel: heave [m] (and, on its own scale, the wave elevation at the platform), pitch
    [deg] and the actions [-] against time [s] over ``seconds``, drawn with PIL (≈ 1 ms a
    frame).

    ``peer``: another panel whose traces are drawn in grey behind these (two controllers on
    the same episode); both then share their vertical scales.
    """

    def __init__(self, width: int, height: int, seconds: float, title: str = "",
                 actions: int = 0, action_label: str = "action [-]") -> None:
        self.width, self.height = int(width), int(height)
        self.seconds = float(seconds)
        self.title = title
        self.n_actions = int(actions)
        self.action_label = action_label
        self.note = ""
        #: (text, RGB) pairs drawn on one line above the note (e.g. the winch colours)
        self.legend: list[tuple[str, tuple[int, int, int]]] = []
        self.size = max(9, round(self.height / 26))
        self.font = _font(self.size)
        self.times: list[float] = []
        self.values: dict[str, list] = {"heave": [], "eta": [], "pitch": [], "action": []}
        self.scales: dict[str, float] = {}
        self.peer: Panel | None = None

    def link(self, other: Panel) -> None:
        """Draw ``other``'s traces behind this panel's and share the scales both ways."""
        self.peer, other.peer = other, self
        other.scales = self.scales

    def sample(self, t: float, heave: float, pitch_deg: float, eta: float,
               action: np.ndarray | None = None) -> None:
        if self.times and t < self.times[-1]:  # a new episode: time starts again
            self.times.clear()
            for v in self.values.values():
                v.clear()
        self.times.append(float(t))
        self.values["heave"].append(float(heave))
        self.values["eta"].append(float(eta))
        self.values["pitch"].append(float(pitch_deg))
        a = np.zeros(self.n_actions) if action is None else np.asarray(action, float)
        self.values["action"].append(a[:self.n_actions].copy())
        for key, floor in (("heave", 1e-6), ("eta", 1e-6), ("pitch", 1e-3)):
            m = max(abs(self.values[key][-1]), floor)
            if m > self.scales.get(key, 0.0):
                self.scales[key] = _nice_ceiling(m)

    def _window(self) -> tuple[float, float]:
        if not self.times:
            return 0.0, self.seconds
        t0 = self.times[0]
        t1 = self.times[-1]
        if t1 - t0 > self.seconds:
            return t1 - self.seconds, t1
        return t0, t0 + self.seconds

    def draw(self) -> np.ndarray:
        """The panel as an RGB image (height, width, 3)."""
        from PIL import Image, ImageDraw

        img = Image.new("RGB", (self.width, self.height), PANEL_BACKGROUND)
        draw = ImageDraw.Draw(img)
        s = self.size
        pad = max(3, s // 3)
        y = pad
        if self.title:
            draw.text((pad, y), self.title, fill=_TEXT, font=self.font)
            y += s + pad
        footer = s + 2 * pad + (s + pad) * (bool(self.note) + bool(self.legend))
        charts = [("heave", "heave [m]")]
        charts.append(("pitch", "pitch [deg]"))
        if self.n_actions:
            charts.append(("action", self.action_label))
        each = (self.height - y - footer) / len(charts)
        t0, t1 = self._window()
        for key, label in charts:
            top = y + s + 2
            box = (pad, top, self.width - pad - 1, int(y + each - pad))
            self._chart(draw, key, label, (pad, y), box, t0, t1)
            y += each
        y = self.height - footer + pad
        if self.legend:
            x = pad
            for text, colour in self.legend:
                draw.text((x, y), text, fill=colour, font=self.font)
                x += draw.textlength(text, font=self.font) + pad
            y += s + pad
        if self.note:
            draw.text((pad, y), self.note, fill=_TEXT, font=self.font)
            y += s + pad
        draw.text((pad, y), f"t [s]  {t0:.4g} … {t1:.4g}", fill=_AXIS, font=self.font)
        return np.asarray(img)

    def _chart(self, draw, key: str, label: str, at, box, t0: float, t1: float) -> None:
        x0, y0, x1, y1 = box
        if y1 - y0 < 6:
            return
        limit = 1.0 if key == "action" else self.scales.get(key, 1.0)
        current = ""
        if self.times:
            last = self.values[key][-1]
            if key != "action":
                current = f"{last:+.3g}"
            elif self.n_actions == 1:
                current = f"{float(last[0]):+.2f}"
        draw.text(at, f"{label}  {current}", fill=_TEXT, font=self.font)
        draw.rectangle(box, outline=_AXIS)
        mid = (y0 + y1) / 2
        draw.line([(x0, mid), (x1, mid)], fill=_AXIS)
        scale_text = f"±{limit:g}"
        draw.text((x1 - 1 - draw.textlength(scale_text, font=self.font), y0 + 1), scale_text,
                  fill=_AXIS, font=self.font)

        def points(times, values, limit=limit):
            if len(times) < 2:
                return []
            t = np.asarray(times)
            v = np.clip(np.asarray(values, float), -limit, limit)
            keep = t >= t0
            t, v = t[keep], v[keep]
            if len(t) > 2 * (x1 - x0):  # at most two points per pixel column
                idx = np.linspace(0, len(t) - 1, 2 * (x1 - x0)).astype(int)
                t, v = t[idx], v[idx]
            px = x0 + (t - t0) / max(t1 - t0, 1e-12) * (x1 - x0)
            py = mid - v / limit * (y1 - y0) / 2
            return list(zip(px.tolist(), py.tolist(), strict=True))

        def traces(panel: Panel, peer: bool) -> None:
            if key == "action":
                acts = np.asarray(panel.values["action"], float).reshape(len(panel.times), -1)
                for j in range(acts.shape[1]):
                    colour = _PEER if peer else _ACTION_COLOURS[j % len(_ACTION_COLOURS)]
                    pts = points(panel.times, acts[:, j])
                    if pts:
                        draw.line(pts, fill=colour, width=1)
                return
            if key == "heave" and not peer:  # the wave at the platform, on its own scale
                pts = points(panel.times, panel.values["eta"], self.scales.get("eta", 1.0))
                if pts:
                    draw.line(pts, fill=TRACE_COLOURS["eta"], width=1)
            pts = points(panel.times, panel.values[key])
            if pts:
                draw.line(pts, fill=_PEER if peer else TRACE_COLOURS[key],
                          width=1 if peer else 2)

        if self.peer is not None and self.peer.times:
            traces(self.peer, True)
        traces(self, False)
        if key == "heave":
            draw.text((x0 + 2, y1 - self.size - 1), f"wave ±{self.scales.get('eta', 1.0):g} m",
                      fill=TRACE_COLOURS["eta"], font=self.font)


def _panel_width(width: int) -> int:
    return max(100, round(0.3 * width))


def panel_shown(width: int, panel: bool | None = None) -> bool:
    """Whether a frame ``width`` px wide gets the side panel (``panel`` None: when ≥ 320)."""
    return width >= 320 if panel is None else bool(panel)


# --------------------------------------------------------------------------- renderer
def _overlay(image: np.ndarray, lines: list[str], size: int) -> np.ndarray:
    from PIL import Image, ImageDraw

    frame = Image.fromarray(image)
    draw = ImageDraw.Draw(frame)
    font = _font(size)
    y = 3
    for text in lines:
        if not text:
            continue
        w = draw.textlength(text, font=font)
        draw.rectangle([3, y, 9 + w, y + size + 4], fill=(0, 0, 0))
        draw.text((6, y + 1), text, fill=(255, 255, 255), font=font)
        y += size + 6
    return np.asarray(frame)


def _label(sim: Simulation) -> str:
    desc = sim.sea.description
    kind = desc.get("kind", "")
    if kind == "irregular":
        sea = f"Hs {desc.get('hs', 0):.3g} m  Tp {desc.get('tp', 0):.3g} s"
    elif kind == "regular":
        sea = f"H {desc.get('height', 0):.3g} m  T {desc.get('period', 0):.3g} s"
    elif sim.sea.n_components:  # a superposition (e.g. a v1 sea-state change): Hs = 4 √m0
        sea = f"Hs {4.0 * np.sqrt(0.5 * np.sum(sim.sea.amplitude**2)):.3g} m"
    else:
        sea = "still water"
    return f"t = {sim.data.time:6.2f} s   {sea}"


def _sea_period(sim: Simulation) -> float | None:
    desc = sim.sea.description
    value = desc.get("tp") or desc.get("period")
    return float(value) if value else None


class SceneRenderer:
    """Renders the current state of a :class:`Simulation` (module docstring): hull, mooring
    lines along their shapes, translucent sea surface, the actuators of ``env`` (ballast
    tanks, winch pay-outs), a camera following the platform, the text overlay and the side
    panel.  Used by :func:`render_frames`, :func:`floatenv.envs.video.render_env` and the
    environments' ``render_mode="rgb_array"``.

    Args:
        sim: the simulation.
        width, height: image size [px], in [16, 4096].
        sea_tiles: sea cells across the fine part of the surface, in [2, 200].
        env: the environment whose actuators to draw (ballast tanks, winches) and whose
            actions :meth:`set_action` records for the panel.
        camera_distance: [m] (default: fit the platform's bounding box); azimuth, elevation
            [deg] (defaults 120 and −25; negative elevation looks down).
        panel: draw the side panel (default: when ``width`` ≥ 320 px); it takes 30 % of the
            width, the 3-D view the rest.
        panel_seconds: time span of the panel [s] (default: 12 wave periods, else 20 s).
        title: name shown above the panel and in the overlay (e.g. the controller's).
    """

    def __init__(self, sim: Simulation, width: int = 640, height: int = 360,
                 sea_tiles: int = 20, *, env=None, camera_distance: float | None = None,
                 azimuth: float | None = None, elevation: float | None = None,
                 panel: bool | None = None, panel_seconds: float | None = None,
                 title: str = "") -> None:
        if not (isinstance(width, (int, np.integer)) and isinstance(height, (int, np.integer))
                and 16 <= width <= 4096 and 16 <= height <= 4096):
            raise ValueError(f"--width and --height must be integers in [16, 4096] px, got "
                             f"{width}×{height}")
        if not (isinstance(sea_tiles, (int, np.integer)) and 2 <= sea_tiles <= 200):
            raise ValueError(f"sea_tiles must be an integer in [2, 200], got {sea_tiles!r}")
        distance, az, el = check_camera(camera_distance, azimuth, elevation)
        if panel_seconds is not None and not (math.isfinite(panel_seconds)
                                              and panel_seconds > 0):
            raise ValueError(f"panel_seconds must be > 0 s, got {panel_seconds!r}")
        self.sim = sim
        self.env = env
        self.title = title
        model, data = sim.model, sim.data
        body = sim.body_id
        show_panel = panel_shown(width, panel)
        self.panel_width = min(_panel_width(width), width - 16) if show_panel else 0
        view_width = width - self.panel_width
        self.width, self.height = int(width), int(height)

        # camera: fit the platform's bounding box, follow the platform horizontally
        lo, hi = _platform_box(model, data, body)
        centre = 0.5 * (lo + hi)
        radius = 0.5 * float(np.linalg.norm(hi - lo))
        self.radius = radius
        self._look_offset = centre[:2] - data.xpos[body][:2]
        self._look_z = float(centre[2])
        fovy = math.radians(float(model.vis.global_.fovy))
        aspect = view_width / height
        half = min(fovy / 2, math.atan(math.tan(fovy / 2) * aspect))
        # the top band holds the overlay: fit the platform below it
        self._font_size = max(9, round(height / 26))
        band = min(((self._font_size + 6) * (1 if show_panel or not title else 2) + 4)
                   / height, 0.35)
        fit = 1.08 * radius / math.sin(half) / (1.0 - band)
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.distance = distance if distance is not None else fit
        self._look_z += band * self.camera.distance * math.tan(fovy / 2)
        self.camera.azimuth = az
        if elevation is None:  # keep the default camera above the water
            clearance = 0.1 * radius - self._look_z
            if clearance > 0 and self.camera.distance > 0:
                el = min(el, -math.degrees(math.asin(min(clearance / self.camera.distance,
                                                         0.99))))
        self.camera.elevation = el
        self.option = mujoco.MjvOption()
        self.option.flags[mujoco.mjtVisFlag.mjVIS_TENDON] = 0  # drawn as lines (below)
        self._platform = _platform_bodies(model, body)

        d = self.camera.distance
        far_clip = float(model.vis.map.zfar * model.stat.extent)
        sea_half = max(1.25 * d, 1.5 * radius)
        sea_far = max(min(40.0 * d, 0.8 * far_clip), sea_half)
        self._sea_far = sea_far
        self.sea = _SeaSurface(sea_half, sea_far, int(sea_tiles))
        self.lines = _MooringLines(sim, env)
        self.tanks = _Tanks(sim, env.actuators) if env is not None and _Tanks.applies(env) \
            else None
        self.line_width = max(1.0, round(height / 180))
        n_tanks = 2 * len(self.tanks.height) if self.tanks is not None else 0
        max_geom = (2 * model.ngeom + 4 * model.nbody + 2 * model.nsite + 200 + n_tanks
                    + self.sea.n_triangles + self.lines.n_segments)
        self.view = _GLView(model, view_width, height, max_geom)

        self._action: np.ndarray | None = None
        self.panel: Panel | None = None
        if self.panel_width:
            n_actions = int(env.action_space.shape[0]) if env is not None else 0
            label = "action [-]"
            if self.tanks is not None:
                label = "pump [-]"
            elif self.lines.winches is not None:
                label = "winch [-]"
            period = _sea_period(sim)
            seconds = panel_seconds or (12 * period if period else 20.0)
            self.panel = Panel(self.panel_width, height, seconds, title, n_actions, label)
            if self.lines.winches is not None:  # the line colours
                self.panel.legend = [("lines:", _TEXT)] + [
                    (text, tuple(int(255 * c) for c in rgb))
                    for text, rgb in zip(("in", "design", "out"), WINCH_COLOURS, strict=True)]

    # ----------------------------------------------------------------------------- API
    def set_action(self, action) -> None:
        """The action the controller gave for the current control step (for the panel)."""
        self._action = None if action is None else np.asarray(action, float).copy()

    def link(self, other: SceneRenderer) -> None:
        """Show ``other``'s traces in this panel and this one's in ``other``'s (same scales)."""
        if self.panel is not None and other.panel is not None:
            self.panel.link(other.panel)

    def render(self, extra: str = "") -> np.ndarray:
        """One RGB frame (H, W, 3) of the current state; ``extra`` is appended to the overlay."""
        sim = self.sim
        model, data = sim.model, sim.data
        body = sim.body_id
        centre = data.xpos[body][:2] + self._look_offset
        cam = self.camera
        cam.lookat[:] = (centre[0], centre[1], self._look_z)
        scene = self.view.scene
        mujoco.mjv_updateScene(model, data, self.option, None, cam,
                               mujoco.mjtCatBit.mjCAT_ALL, scene)
        self._clip(scene)
        if self.tanks is not None:
            self._translucent_hull(scene)
            self.tanks.add(scene)
        self.lines.add(scene, self.line_width, 2e-3 * cam.distance)
        self.sea.add(scene, sim, centre, self._eye())
        image = self.view.render()
        label = _label(sim) + (f"   {extra}" if extra else "")
        image = _overlay(image, [self.title if not self.panel else "", label],
                         self._font_size)
        if self.panel is None:
            return image
        self._sample()
        return np.concatenate([image, self.panel.draw()], axis=1)

    def _clip(self, scene: mujoco.MjvScene) -> None:
        """Near and far planes from the view instead of the model's extent (which the
        anchors of long lines make large: the near plane would cut the platform)."""
        near = min(0.05 * self.camera.distance, 0.5 * self.radius)
        far = 2.0 * (self._sea_far + self.camera.distance)
        for c in scene.camera:
            if c.frustum_near > near:
                scale = near / c.frustum_near
                c.frustum_near = near
                c.frustum_top *= scale
                c.frustum_bottom *= scale
                c.frustum_center *= scale
            c.frustum_far = min(c.frustum_far, max(far, 10.0 * c.frustum_near))

    def _eye(self) -> np.ndarray:
        """World position of the camera [m]."""
        cam = self.camera
        az, el = math.radians(cam.azimuth), math.radians(cam.elevation)
        forward = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az),
                            math.sin(el)])
        return np.asarray(cam.lookat, float) - cam.distance * forward

    def _translucent_hull(self, scene: mujoco.MjvScene) -> None:
        """Make the hull translucent below the waterline (the tanks show through it) and
        opaque above.  MuJoCo sorts translucent geoms by their centres, so a hull member
        crossing the surface, whose centre is under water, would be drawn before the sea
        behind it: vertical cylinders, capsules and boxes are cut in two at the waterline."""
        geom_body = self.sim.model.geom_bodyid
        types = (mujoco.mjtGeom.mjGEOM_CYLINDER, mujoco.mjtGeom.mjGEOM_CAPSULE,
                 mujoco.mjtGeom.mjGEOM_BOX)
        for k in range(scene.ngeom):
            g = scene.geoms[k]
            if not (g.objtype == mujoco.mjtObj.mjOBJ_GEOM
                    and g.category == mujoco.mjtCatBit.mjCAT_DYNAMIC
                    and self._platform[geom_body[g.objid]]):
                continue
            alpha = float(g.rgba[3])
            below = min(alpha, HULL_ALPHA_WITH_TANKS)
            above = min(alpha, HULL_ALPHA_ABOVE_WATER)
            axis = np.asarray(g.mat, float).reshape(3, 3)[:, 2]
            half = float(g.size[2])
            centre = np.asarray(g.pos, float)
            cut = -centre[2] / axis[2] if abs(axis[2]) > 0.5 else math.inf
            if g.type not in types or abs(cut) >= half or scene.ngeom >= scene.maxgeom:
                g.rgba[3] = below if centre[2] < 0 else above
                continue
            piece = scene.geoms[scene.ngeom]  # the part from −half to the cut
            mujoco.mjv_initGeom(piece, g.type, np.array(g.size, float), centre,
                                np.array(g.mat, float).ravel(), np.array(g.rgba))
            for name in ("matid", "texid", "texuniform", "emission", "specular", "shininess",
                         "reflectance", "category", "objtype", "objid", "dataid"):
                setattr(piece, name, getattr(g, name))
            piece.texrepeat[:] = g.texrepeat
            scene.ngeom += 1
            for geom, lo, hi in ((piece, -half, cut), (g, cut, half)):
                mid = 0.5 * (lo + hi)
                geom.size[2] = 0.5 * (hi - lo)
                geom.pos[:] = centre + mid * axis
                geom.rgba[3] = above if centre[2] + mid * axis[2] > 0 else below

    def _sample(self) -> None:
        sim = self.sim
        m = sim.motions()
        p = sim.data.xpos[sim.body_id]
        t = sim.data.time
        eta = sim_ramp(t, sim.ramp_time) * float(
            sim.sea.elevation(np.array([p[0]]), np.array([p[1]]), t)[0])
        self.panel.sample(t, m[2], math.degrees(m[4]), eta, self._action)
        act = getattr(self.env, "actuators", None)
        if self.tanks is not None:
            fills = act.volumes / act.capacity
            self.panel.note = "fill " + " ".join(f"{100 * f:.0f}%" for f in fills[:6])
        elif self.lines.winches is not None:
            k = int(np.argmax(np.abs(act.offset))) if len(act.offset) else 0
            self.panel.note = f"pay-out max {act.offset[k]:+.3g} m" if len(act.offset) \
                else ""

    def close(self) -> None:
        self.view.close()


def render_frames(sim: Simulation, seconds: float, fps: float = 25.0, width: int = 640,
                  height: int = 360, sea_tiles: int = 20, progress=None, *,
                  camera_distance: float | None = None, azimuth: float | None = None,
                  elevation: float | None = None, panel: bool | None = None,
                  title: str = "") -> list[np.ndarray]:
    """Step ``sim`` for ``seconds`` [s] and return RGB frames (H, W, 3) at ``fps`` (the
    options as in :class:`SceneRenderer`; the panel spans ``seconds``)."""
    if not (np.isfinite(seconds) and seconds > 0):
        raise ValueError(f"--seconds must be > 0, got {seconds}")
    if not (1 <= fps <= 120):
        raise ValueError(f"--fps must be in [1, 120], got {fps}")
    scene = SceneRenderer(sim, width, height, sea_tiles, camera_distance=camera_distance,
                          azimuth=azimuth, elevation=elevation, panel=panel,
                          panel_seconds=seconds, title=title)
    dt = sim.model.opt.timestep
    per_frame = max(1, int(round(1.0 / (fps * dt))))
    frames = []
    n_frames = int(np.ceil(seconds * fps))
    try:
        for k in range(n_frames):
            frames.append(scene.render())
            sim.step(per_frame)
            if progress:
                progress(k + 1, n_frames)
    finally:
        scene.close()
    return frames


# ------------------------------------------------------------------------------ video
def _count_frames(path: Path) -> int:
    if path.suffix.lower() == ".gif":
        from PIL import Image

        with Image.open(path) as img:
            return int(getattr(img, "n_frames", 1))
    import imageio_ffmpeg

    return int(imageio_ffmpeg.count_frames_and_secs(str(path))[0])


_BANNER = ("ffmpeg version", "built with", "configuration:", "lib", "Input #", "Stream #",
           "Duration:", "Metadata:")


def _encoder_message(err: BaseException, limit: int = 800) -> str:
    """The encoder's error lines (ffmpeg's version banner and stream listing left out)."""
    lines = [line.strip() for line in str(err).splitlines() if line.strip()]
    lines = [line for line in lines if not line.startswith(_BANNER)]
    words = ("error", "fail", "invalid", "denied", "no such", "cannot", "not ", "space")
    errors = [line for line in lines if any(w in line.lower() for w in words)]
    message = " | ".join(dict.fromkeys(errors or lines)) or type(err).__name__
    return message if len(message) <= limit else message[:limit] + " …"


def write_video(frames: list[np.ndarray], path: str | Path, fps: float = 25.0) -> Path:
    """Write frames to an MP4 (H.264 via imageio-ffmpeg) or, for ``.gif``, an animated GIF,
    and check that the file holds them; :class:`RenderingError` with the encoder's message
    when it fails (nothing is left at ``path`` then)."""
    import imageio.v2 as imageio

    path = check_video_path(path)
    if not frames:
        raise ValueError("no frames to write")
    gif = path.suffix.lower() == ".gif"
    if not gif and (frames[0].shape[0] % 2 or frames[0].shape[1] % 2):
        # H.264 in yuv420p needs even sizes: repeat the last row/column
        h, w = frames[0].shape[:2]
        frames = [np.pad(f, ((0, h % 2), (0, w % 2), (0, 0)), mode="edge") for f in frames]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if gif:  # duration: per frame [ms]
            imageio.mimsave(path, frames, duration=1000.0 / fps, loop=0)
        else:
            imageio.mimsave(path, frames, fps=fps, codec="libx264", macro_block_size=1,
                            quality=7)
        if not (path.is_file() and path.stat().st_size > 0):  # ffmpeg does not always raise
            raise RenderingError(f"the encoder wrote no file at {str(path)!r} (ffmpeg's "
                                 f"messages above)")
        count = _count_frames(path)
    except RenderingError:
        path.unlink(missing_ok=True)
        raise
    except Exception as err:  # the encoder's errors: OSError, BrokenPipeError, RuntimeError
        if path.is_file():
            path.unlink()
        raise RenderingError(f"could not write the video {str(path)!r}: "
                             f"{type(err).__name__}: {_encoder_message(err)}") from err
    if count < len(frames):
        path.unlink(missing_ok=True)
        raise RenderingError(f"the video {str(path)!r} holds {count} of {len(frames)} frames")
    return path
