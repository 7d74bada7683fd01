// The check of a simulation's state after a step call, fast path: floatenv/simulation.py
// Simulation.check_state() calls it first and runs its own check (which names what failed)
// only when this one does not pass the state.
#include <cmath>

#include <mujoco/mujoco.h>

#define FLOATENV_API __attribute__((visibility("default")))

// 0 if the state of `d` passes: MuJoCo's bad-state warning counts are still those given
// (bad qpos, qvel, qacc), qpos and qvel are finite, the motion point is within the excursion
// limit of its reference and, with `n_points` >= 0, the pose is within the platform's limits;
// 1 otherwise. `check`: the motion point (body frame, 3), its reference (3), the excursion
// limit [m], then for the limits the cosine of the largest inclination, the seabed height
// [m], the deck floor [m], the body's up axis (3) and the keel then deck points (body
// frame, 3 × n_points row-major, the first n_keel of them keel points).
extern "C" FLOATENV_API int floatenv_state_ok(const mjModel* m, const mjData* d, int body,
                                              int bad_qpos, int bad_qvel, int bad_qacc,
                                              const mjtNum* check, int n_points, int n_keel) {
  const int warnings[3] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};
  const int counts[3] = {bad_qpos, bad_qvel, bad_qacc};
  for (int k = 0; k < 3; k++) {
    if (d->warning[warnings[k]].number != counts[k]) return 1;
  }
  for (int i = 0; i < m->nq; i++) {
    if (!std::isfinite(d->qpos[i])) return 1;
  }
  for (int i = 0; i < m->nv; i++) {
    if (!std::isfinite(d->qvel[i])) return 1;
  }
  const mjtNum* pos = d->xpos + 3 * body;
  const mjtNum* rot = d->xmat + 9 * body;
  mjtNum point[3];
  mju_mulMatVec3(point, rot, check);
  for (int k = 0; k < 3; k++) {
    if (!(std::fabs(pos[k] + point[k] - check[3 + k]) <= check[6])) return 1;
  }
  if (n_points < 0) return 0;
  const mjtNum* row = rot + 6;  // the third row of the rotation (body to world)
  const mjtNum* up = check + 10;
  if (!(row[0] * up[0] + row[1] * up[1] + row[2] * up[2] >= check[7])) return 1;
  const mjtNum* points = check + 13;
  for (int j = 0; j < n_points; j++) {
    mjtNum z = pos[2] + row[0] * points[j] + row[1] * points[n_points + j]
               + row[2] * points[2 * n_points + j];
    if (!(z >= (j < n_keel ? check[8] : check[9]))) return 1;
  }
  return 0;
}
