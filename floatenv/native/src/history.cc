// A control step's block of physics steps read back from MuJoCo's sensor history: the time,
// the motions of the motion point and the tendon lines' tensions at the start of each step.
// The arithmetic is that of floatenv/simulation.py histories(), operation by operation (the
// reference; tests/test_simulation.py compares the two bit for bit), so the environments'
// costs and observations do not depend on which one ran.
#include <cmath>
#include <vector>

#include <mujoco/mujoco.h>

#include "rigid.h"

namespace {

// A history sensor's ring in d->history: [user, cursor, times(n), values(n × dim)], the
// cursor at the newest sample.
struct Ring {
  const mjtNum* times;
  const mjtNum* values;
  int n, dim, cursor;
};

bool ReadRing(const mjModel* m, const mjData* d, int sensor, Ring* ring) {
  if (sensor < 0 || sensor >= m->nsensor || m->sensor_historyadr[sensor] < 0) return false;
  const mjtNum* buf = d->history + m->sensor_historyadr[sensor];
  ring->n = m->sensor_history[2 * sensor];
  ring->dim = m->sensor_dim[sensor];
  ring->cursor = static_cast<int>(buf[1]);
  ring->times = buf + 2;
  ring->values = buf + 2 + ring->n;
  return true;
}

// q ⊗ conj(r) and its rotation vector, as floatenv/rigid.py rotation_vectors() — written out
// rather than rigid.h's RotationVector (mju_mulQuat, rigid.rotation_vector), whose products
// sum in another order and would differ from the numpy reference in the last bits.
void RowRotationVector(const mjtNum q[4], const mjtNum r[4], mjtNum out[3]) {
  mjtNum w = q[0] * r[0] + q[1] * r[1] + q[2] * r[2] + q[3] * r[3];
  mjtNum v[3] = {q[1] * r[0] - q[0] * r[1] - q[2] * r[3] + q[3] * r[2],
                 q[2] * r[0] - q[0] * r[2] + q[1] * r[3] - q[3] * r[1],
                 q[3] * r[0] - q[0] * r[3] - q[1] * r[2] + q[2] * r[1]};
  mjtNum sign = w < 0.0 ? -1.0 : 1.0;  // the w >= 0 half
  for (mjtNum& x : v) x *= sign;
  mjtNum s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  mjtNum scale = 2.0 * std::atan2(s, std::fabs(w)) / (s > 1e-300 || std::isnan(s) ? s : 1e-300);
  if (s < 1e-14) scale = 2.0;
  for (int i = 0; i < 3; i++) out[i] = scale * v[i];
}

// v turned by the unit quaternion q: v + 2 w (u × v) + 2 u × (u × v), as rigid.quat_rotate().
void QuatRotate(const mjtNum q[4], const mjtNum v[3], mjtNum out[3]) {
  const mjtNum* u = q + 1;
  mjtNum t[3], c[3];
  floatenv::Cross3(u, v, t);
  for (mjtNum& x : t) x *= 2.0;
  floatenv::Cross3(u, t, c);
  for (int i = 0; i < 3; i++) out[i] = v[i] + q[0] * t[i] + c[i];
}

}  // namespace

#define FLOATENV_API __attribute__((visibility("default")))

// The last `last` steps, oldest first, as rows of `out`: [time, surge, sway, heave, roll,
// pitch, yaw, the n_lines tendon tensions]. `sensors`: the body position and quaternion
// sensors, then each line's tendon length and velocity sensors; `tendons`: the lines' tendon
// ids; `frame`: the motion point (body frame), its reference position and the reference
// orientation (10 numbers). Returns 0, or 1 if a sensor keeps no history, 2 if `last` is
// outside [1, kept samples], 3 if the rings' cursors differ (sensors out of step).
extern "C" FLOATENV_API int floatenv_block_history(const mjModel* m, const mjData* d,
                                                   const int* sensors, const int* tendons,
                                                   int n_lines, int last, const mjtNum* frame,
                                                   mjtNum* out) {
  Ring pos, quat;
  if (!ReadRing(m, d, sensors[0], &pos) || !ReadRing(m, d, sensors[1], &quat)) return 1;
  if (last < 1 || last > pos.n) return 2;
  if (quat.n != pos.n || quat.cursor != pos.cursor) return 3;
  std::vector<Ring> lines(2 * n_lines);  // each line's length ring, then each rate ring
  for (int k = 0; k < 2 * n_lines; k++) {
    if (!ReadRing(m, d, sensors[2 + k], &lines[k])) return 1;
    if (lines[k].n != pos.n || lines[k].cursor != pos.cursor) return 3;
  }
  const int n = pos.n, width = 7 + n_lines;
  for (int i = 0; i < last; i++) {
    const int row = (pos.cursor + 1 + n - last + i) % n;
    mjtNum* o = out + i * width;
    o[0] = pos.times[row];
    const mjtNum* p = pos.values + 3 * row;
    mjtNum turned[3];
    QuatRotate(quat.values + 4 * row, frame, turned);
    for (int k = 0; k < 3; k++) o[1 + k] = p[k] + turned[k] - frame[3 + k];
    RowRotationVector(quat.values + 4 * row, frame + 6, o + 4);
    for (int k = 0; k < n_lines; k++) {
      const int t = tendons[k];
      mjtNum stretch = lines[k].values[row] - m->tendon_lengthspring[2 * t + 1];
      mjtNum taut = m->tendon_stiffness[t] * stretch
                    + m->tendon_damping[t] * lines[n_lines + k].values[row];
      taut = std::isnan(taut) || taut > 0.0 ? taut : 0.0;  // np.maximum keeps a NaN
      o[7 + k] = stretch > 0.0 ? taut : 0.0;
    }
  }
  return 0;
}
