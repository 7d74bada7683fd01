"""Small rigid-body helpers: rotation vectors and matrices (angles in radians)."""

from __future__ import annotations

import mujoco
import numpy as np


def rotation_from_vector(rotvec: np.ndarray) -> np.ndarray:
    """Rotation matrix of a rotation vector [rad] (Rodrigues' formula)."""
    angle = float(np.linalg.norm(rotvec))
    if angle < 1e-15:
        return np.eye(3)
    k = np.asarray(rotvec, float) / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


def rotation_vector(quat: np.ndarray, quat_ref: np.ndarray) -> np.ndarray:
    """Rotation vector [rad], world axes, that turns orientation ``quat_ref`` into ``quat``.

    Quaternions are MuJoCo's (w, x, y, z).  For small angles the components are roll, pitch
    and yaw.
    """
    rel = np.empty(4)
    mujoco.mju_mulQuat(rel, np.asarray(quat, float),
                       np.array([quat_ref[0], -quat_ref[1], -quat_ref[2], -quat_ref[3]]))
    if rel[0] < 0:
        rel = -rel
    s = np.linalg.norm(rel[1:])
    if s < 1e-14:
        return 2.0 * rel[1:]
    return 2.0 * np.arctan2(s, rel[0]) * rel[1:] / s


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (N,3) arrays, or of a (3,) vector with (N,3) rows.

    ``numpy.cross`` spends most of its time in argument handling for small arrays; this is
    the hot path of the force model.
    """
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def moment_sum(arm: np.ndarray, force: np.ndarray) -> np.ndarray:
    """Σ arm_i × force_i for (N,3) arrays [N·m]."""
    return np.array([
        arm[:, 1] @ force[:, 2] - arm[:, 2] @ force[:, 1],
        arm[:, 2] @ force[:, 0] - arm[:, 0] @ force[:, 2],
        arm[:, 0] @ force[:, 1] - arm[:, 1] @ force[:, 0],
    ])


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton products of (…, 4) quaternions (w, x, y, z), as ``mju_mulQuat``."""
    aw, ax, ay, az = np.moveaxis(np.asarray(a, float), -1, 0)
    bw, bx, by, bz = np.moveaxis(np.asarray(b, float), -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N, 3) vectors ``v`` (or one (3,) vector) turned by unit quaternions ``q`` (N, 4):
    v + 2 w (u × v) + 2 u × (u × v)."""
    q = np.asarray(q, float)
    w, u = q[:, :1], q[:, 1:]
    v = np.asarray(v, float)
    t = 2.0 * cross(u, v if v.ndim == 2 else v[None, :])
    return v + w * t + cross(u, t)


def rotation_vectors(quats: np.ndarray, quat_ref: np.ndarray) -> np.ndarray:
    """:func:`rotation_vector` of many orientations (N, 4) against one reference (4,) or one
    per row (N, 4): (N, 3) [rad].  Element-wise only (no matrix products), so a row's result
    does not depend on how many rows are computed together."""
    q = np.asarray(quats, float)
    r = np.asarray(quat_ref, float)
    qw, qx, qy, qz = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    rw, rx, ry, rz = r[..., 0], r[..., 1], r[..., 2], r[..., 3]
    # q ⊗ conj(r)
    w = qw * rw + qx * rx + qy * ry + qz * rz
    vec = np.stack([qx * rw - qw * rx - qy * rz + qz * ry,
                    qy * rw - qw * ry + qx * rz - qz * rx,
                    qz * rw - qw * rz - qx * ry + qy * rx], axis=1)
    vec *= np.where(w < 0.0, -1.0, 1.0)[:, None]  # the w >= 0 half
    s = np.sqrt(vec[:, 0] ** 2 + vec[:, 1] ** 2 + vec[:, 2] ** 2)
    scale = 2.0 * np.arctan2(s, np.abs(w)) / np.maximum(s, 1e-300)
    return np.where(s < 1e-14, 2.0, scale)[:, None] * vec
