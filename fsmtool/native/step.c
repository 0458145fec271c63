/* fsmtool's quiet control step in C: a MuJoCo control callback that reads the compiled Program's tables.
 *
 * Python compiles everything (fsmtool/sim/program.py, feedback.py, fsm.tables, falls.fall_rules) and hands
 * this module the addresses of its numpy arrays; the callback only indexes them. Per simulation and per
 * control step it builds the observation row, applies the phase's gain matrix, runs the FSM's exits and
 * switches by table lookup, screens for falls, integrates the effort and logs every transition and contact
 * change for Python to replay into the metrics. A simulation that falls keeps the state it fell in
 * (mj_getState, passed in as a pointer: this module links nothing) and is left alone for the rest of the
 * call. Nothing here allocates; a simulation is found from mjData.userdata = {index, token}, so a callback
 * that meets another model's data does nothing.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include <mujoco/mjdata.h>
#include <mujoco/mjmodel.h>

/* Integer scalars, in the order of SCALARS. */
enum {
  S_N, S_P, S_S, S_WIDTH, S_NQ, S_NV, S_NSENS, S_NU, S_K, S_NFORWARD, S_NCONTROL, S_NRULE, S_NNONFOOT,
  S_HAS_BLENDS, S_RAMPS, S_CLIP, S_RECORD, S_LOGCAP, S_PITCH_Q, S_ROOT_Z, S_EFFORT_RING, S_COM_COL,
  S_NSTATE, S_STATE_SIG, S_SENS_STRIDE, S_NTAU, S_ROLL_Q, S_NEFFORT, S_FREE_QUAT, S_FREE_OMEGA, S_FREE_COL,
  S_COUNT
};
static const char* SCALAR_NAMES[] = {
  "n", "P", "S", "width", "nq", "nv", "nsens", "nu", "k", "nforward", "n_control", "n_rule", "n_nonfoot",
  "has_blends", "ramps", "clip", "record", "log_capacity", "pitch_qpos", "height_qpos", "effort_ring", "com_col",
  "nstate", "state_sig", "prevsens_stride", "n_tau", "roll_qpos", "n_effort", "free_quat", "free_omega",
  "free_col"};

/* Real scalars, in the order of REALS. */
enum {
  R_DT, R_TOL, R_TOKEN, R_PITCH_SIGN, R_PITCH_OFFSET, R_ROOT_Z0, R_HIP_HEIGHT, R_LEVER_FWD, R_LEVER_UP,
  R_FALL_HIP, R_FALL_PITCH, R_ROLL_SIGN, R_ROLL_OFFSET, R_COUNT
};
static const char* REAL_NAMES[] = {
  "dt", "time_tolerance", "token", "pitch_sign", "pitch_offset", "height_qpos0", "hip_height", "lever_forward",
  "lever_up", "fall_hip", "fall_pitch", "roll_sign", "roll_offset"};

/* Arrays, in the order of POINTERS: (name, element kind, element count as a product of scalars). */
enum {
  A_GAINS, A_DURATIONS, A_SUCCESSOR, A_SEGMENT, A_TOUCH_FOOT, A_TIMED, A_NEVER, A_CYCLE_END, A_RAMPED,
  A_SEG_END, A_SEG_IMMEDIATE, A_SEG_FIRST, A_SEG_DRAMP, A_SEG_GRAMP, A_RULES, A_RULE_BOUNDS, A_LEG_CTRL,
  A_CTRL_LOW, A_CTRL_HIGH, A_FOOT_COL, A_EFFORT_COL, A_NONFOOT_COL, A_ANKLE_Z_COL, A_ISTATE, A_DSTATE,
  A_PREVSENS, A_OBS, A_LOG, A_LOG_COM, A_LOG_COUNT, A_FALL_STATE, A_GET_STATE, A_GAIN_COLS, A_GAIN_NCOLS,
  A_RULE_COLS, A_RULE_NCOLS, A_REC_OBS, A_REC_TAU, A_REC_PHASE, A_REC_BLEND, A_FREE_REST, A_COUNT
};
static const char* POINTER_NAMES[] = {
  "gains", "durations", "successor", "segment", "touch_foot", "timed", "never", "cycle_end", "ramped",
  "seg_end", "seg_immediate", "seg_first", "seg_duration_ramp", "seg_gain_ramp", "rules", "rule_bounds",
  "leg_ctrl", "ctrl_low", "ctrl_high", "foot_col", "effort_col", "nonfoot_col", "ankle_z_col", "istate",
  "dstate", "prevsens", "obs", "log", "log_com", "log_count", "fall_state", "get_state", "gain_cols",
  "gain_ncols", "rule_cols", "rule_ncols", "rec_obs", "rec_tau", "rec_phase", "rec_blend", "free_rest"};

/* Columns of the per-simulation state rows. Every row a simulation writes at each control step (these,
 * prevsens, obs) fills whole 64-byte cache lines of its own: the batch's threads run neighbouring
 * simulations at once, and rows sharing a line would pass it between the cores at every step. */
enum { I_PHASE, I_ENTRY_STEP, I_TOUCH, I_STATUS, I_STOP_STEP, I_CALLS, I_FEET0, I_FEET1, I_COLS };
static const char* ICOL_NAMES[] = {"phase", "entry_step", "touch_foot", "status", "stop_step", "calls",
                                   "feet0", "feet1"};
/* The torques: a planar body's 6 or a 3D one's 12 leg channels, then its held joints' servos. The effort
 * integral and its block take MAX_EFFORT columns each: the leg channels only. */
#define MAX_TAU 64
#define MAX_EFFORT 12
enum { D_ENTRY_TIME, D_SEG_START, D_DURATION, D_DEADLINE, D_DUE, D_WAKE, D_EFF_TOTAL,
       D_EFF_BLOCK = D_EFF_TOTAL + MAX_EFFORT, D_COLS = 32 };
static const char* DCOL_NAMES[] = {"entry_time", "segment_start", "duration", "deadline", "due_time",
                                   "wake", "effort_total", "effort_block"};
enum { RUNNING = 0, FELL = 1, STOPPED = 2 };
enum { LOG_TRANSITION = 0, LOG_CONTACT = 1, LOG_COLS = 4 };
#define NO_FOOT 2
#define MAX_WIDTH 4096
#define MAX_RULES 64

typedef void (*GetState)(const mjModel* m, const mjData* d, mjtNum* state, int sig); /* mj_getState */

typedef struct {
  int64_t s[S_COUNT];
  double r[R_COUNT];
  void* a[A_COUNT];
  int armed;
} Context;

static Context g_ctx;
static int g_configured = 0;
static volatile int g_armed = 0;

#define I64(name) ((int64_t*)c->a[name])
#define F64(name) ((double*)c->a[name])

static double clamp01(double x) { /* numpy's minimum(maximum(x, 0), 1): NaN stays NaN */
  x = (x < 0.0) ? 0.0 : x;
  return (x > 1.0) ? 1.0 : x;
}

static double upto1(double x) { return (x > 1.0) ? 1.0 : x; } /* np.minimum(x, 1.0) */

static double segment_progress(const Context* c, const int64_t* is, const double* ds, double now) {
  int64_t seg = I64(A_SEGMENT)[is[I_PHASE]];
  double start = ds[D_SEG_START];
  double span = F64(A_SEG_END)[seg] - start;
  return clamp01((now - start) / (span > 0 ? span : INFINITY));
}

static double current_duration(const Context* c, int64_t i, const int64_t* is, double progress) {
  int64_t phase = is[I_PHASE];
  if (I64(A_RAMPED)[phase]) {
    const double* ramp = F64(A_SEG_DRAMP) + 2 * I64(A_SEGMENT)[phase];
    return ramp[0] + (ramp[1] - ramp[0]) * progress;
  }
  return F64(A_DURATIONS)[i * c->s[S_P] + phase];
}

static void set_duration(const Context* c, const int64_t* is, double* ds, double duration) {
  ds[D_DURATION] = duration;
  ds[D_DEADLINE] = I64(A_TIMED)[is[I_PHASE]] ? ds[D_ENTRY_TIME] + duration - c->r[R_TOL] : INFINITY;
  ds[D_WAKE] = ds[D_DEADLINE] < ds[D_DUE] ? ds[D_DEADLINE] : ds[D_DUE];
}

/* fsm.enter for one simulation: gather the rows of the phase just entered. */
static void enter(const Context* c, int64_t i, int64_t* is, double* ds, double now) {
  int64_t phase = is[I_PHASE], seg = I64(A_SEGMENT)[phase];
  ds[D_DUE] = seg < c->s[S_S] - 1 ? F64(A_SEG_END)[seg] - c->r[R_TOL] : INFINITY;
  set_duration(c, is, ds, current_duration(c, i, is, segment_progress(c, is, ds, now)));
  is[I_TOUCH] = I64(A_TOUCH_FOOT)[phase];
}

/* Every column of the row finite? (No early exit: the loop stays branch-free.) */
static int all_finite(const double* obs, int64_t w) {
  int ok = 1;
  for (int64_t col = 0; col < w; col++) ok &= fabs(obs[col]) <= DBL_MAX;
  return ok;
}

/* Row `row` (w wide) times obs, summed in column order. On a finite row only the columns listed in `cols`
 * are visited: the row's others hold 0, and adding the zero products changes no sum (but the sign of a
 * zero one), so the result is the full sum's. A non-finite row takes the full sum: 0 * inf is NaN. */
static double dot(const double* row, const double* obs, int64_t w, const int64_t* cols, int64_t ncols,
                  int finite) {
  double sum = 0.0;
  if (finite)
    for (int64_t k = 0; k < ncols; k++) sum += row[cols[k]] * obs[cols[k]];
  else
    for (int64_t col = 0; col < w; col++) sum += row[col] * obs[col];
  return sum;
}

static void product(const Context* c, int64_t i, int64_t phase, const double* obs, double* tau, int finite) {
  int64_t w = c->s[S_WIDTH], at = i * c->s[S_P] + phase;
  const int64_t ntau = c->s[S_NTAU];
  const double* g = F64(A_GAINS) + at * ntau * w;
  const int64_t* cols = I64(A_GAIN_COLS) + at * w;
  for (int j = 0; j < ntau; j++, g += w) tau[j] = dot(g, obs, w, cols, I64(A_GAIN_NCOLS)[at], finite);
}

/* metrics.falls' exact rules, run only where a fall screen fired. */
static int fell(const Context* c, const double* obs) {
  int64_t sensor = c->s[S_NQ] + c->s[S_NV];
  for (int64_t col = 0; col < sensor; col++)
    if (!isfinite(obs[col])) return 1;
  for (int64_t k = 0; k < c->s[S_NNONFOOT]; k++)
    if (obs[I64(A_NONFOOT_COL)[k]] > 0) return 1;
  double pitch = c->r[R_PITCH_SIGN] * (obs[c->s[S_PITCH_Q]] - c->r[R_PITCH_OFFSET]);
  double hip_z = obs[c->s[S_ROOT_Z]] - c->r[R_ROOT_Z0] + c->r[R_HIP_HEIGHT]
                 + c->r[R_LEVER_FWD] * sin(pitch) + c->r[R_LEVER_UP] * cos(pitch);
  double za = obs[I64(A_ANKLE_Z_COL)[0]], zb = obs[I64(A_ANKLE_Z_COL)[1]];
  if (hip_z - (za < zb ? za : zb) < c->r[R_FALL_HIP]) return 1;
  if (fabs(pitch) > c->r[R_FALL_PITCH]) return 1;
  if (c->s[S_ROLL_Q] < 0) return 0; /* a planar body: no roll */
  return fabs(c->r[R_ROLL_SIGN] * (obs[c->s[S_ROLL_Q]] - c->r[R_ROLL_OFFSET])) > c->r[R_FALL_PITCH];
}

static void log_event(const Context* c, int64_t step, int64_t i, int64_t kind, int64_t value, double com) {
  int64_t at = __atomic_fetch_add(I64(A_LOG_COUNT), 1, __ATOMIC_RELAXED);
  if (at >= c->s[S_LOGCAP]) return; /* Python sees count > capacity and refuses the chunk */
  int64_t* row = I64(A_LOG) + at * LOG_COLS;
  row[0] = step, row[1] = i, row[2] = kind, row[3] = value;
  F64(A_LOG_COM)[at] = com;
}

/* A free root's yaw, pitch, roll and their rates into the row's derived columns, from its quaternion and
 * body-frame angular velocity taken from its rest orientation (free_rest: the rest quaternion's conjugate
 * (w, x, y, z), then its rotation matrix row by row): fsmtool/body/free.py's formulas in its order (the
 * yaw unwrapped against the row's last one). */
static void free_root_angles(const Context* c, double* obs) {
  const double* a = obs + c->s[S_FREE_QUAT];
  const double* w_body = obs + c->s[S_FREE_OMEGA];
  const double* r = F64(A_FREE_REST);
  const double* m = r + 4;
  double* out = obs + c->s[S_FREE_COL];
  const double two_pi = 2.0 * M_PI;
  double q[4] = {a[0] * r[0] - a[1] * r[1] - a[2] * r[2] - a[3] * r[3],
                 a[0] * r[1] + a[1] * r[0] + a[2] * r[3] - a[3] * r[2],
                 a[0] * r[2] - a[1] * r[3] + a[2] * r[0] + a[3] * r[1],
                 a[0] * r[3] + a[1] * r[2] - a[2] * r[1] + a[3] * r[0]};
  double om[3];
  for (int k = 0; k < 3; k++) /* the angular velocity in the rest-turned body frame: R_rest w */
    om[k] = w_body[0] * m[3 * k] + w_body[1] * m[3 * k + 1] + w_body[2] * m[3 * k + 2];
  double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  double r00 = 1.0 - 2.0 * (y * y + z * z), r10 = 2.0 * (x * y + w * z), r20 = 2.0 * (x * z - w * y);
  double r21 = 2.0 * (y * z + w * x), r22 = 1.0 - 2.0 * (x * x + y * y);
  double theta = atan2(-r20, sqrt(r00 * r00 + r10 * r10));
  double yaw = atan2(r10, r00), turn = yaw - out[0];
  yaw = out[0] + (turn - two_pi * nearbyint(turn / two_pi));
  double roll = atan2(r21, r22), cr = cos(roll), sr = sin(roll);
  double theta_rate = om[1] * cr - om[2] * sr;
  double yaw_rate = (om[1] * sr + om[2] * cr) / cos(theta);
  double roll_rate = om[0] + yaw_rate * sin(theta);
  out[0] = yaw, out[1] = -theta, out[2] = roll, out[3] = yaw_rate, out[4] = -theta_rate, out[5] = roll_rate;
}

/* The observation row of simulation i: qpos, qvel, then the sensors of the state before the last substep
 * (run.py's obs; the blend column is the law's to set), then a free root's angles. */
static void observe(const Context* c, int64_t i, const mjData* d, double* obs) {
  const int64_t nq = c->s[S_NQ], nv = c->s[S_NV];
  memcpy(obs, d->qpos, nq * sizeof(double));
  memcpy(obs + nq, d->qvel, nv * sizeof(double));
  memcpy(obs + nq + nv, F64(A_PREVSENS) + i * c->s[S_SENS_STRIDE], c->s[S_NSENS] * sizeof(double));
  if (c->s[S_FREE_QUAT] >= 0) free_root_angles(c, obs);
}

/* The progress through the current segment, with a ramped phase's duration brought up to it; 0 when the
 * program ramps nothing. */
static double follow_ramps(const Context* c, int64_t i, const int64_t* is, double* ds, double now) {
  if (!c->s[S_RAMPS]) return 0.0;
  double progress = segment_progress(c, is, ds, now);
  set_duration(c, is, ds, current_duration(c, i, is, progress));
  return progress;
}

/* The phase's law on the row: its blend (into the blend column when the program blends), then the gain
 * product into tau. Returns whether the row is finite; *blend gets the blend, which the recording keeps. */
static int apply_law(const Context* c, int64_t i, const int64_t* is, const double* ds, double* obs,
                     double now, double* tau, double* blend) {
  const int64_t w = c->s[S_WIDTH], blend_col = c->s[S_NQ] + c->s[S_NV] + c->s[S_NSENS] + 1;
  *blend = upto1((now - ds[D_ENTRY_TIME]) / ds[D_DURATION]);
  if (c->s[S_HAS_BLENDS]) obs[blend_col] = *blend;
  int finite = all_finite(obs, w);
  product(c, i, is[I_PHASE], obs, tau, finite);
  return finite;
}

/* The fall screens: is the row within every rule's bound? A non-finite row makes every screen NaN, and
 * NaN <= bound is false, so it is never quiet. */
static int screens_quiet(const Context* c, const double* obs, int finite) {
  const int64_t w = c->s[S_WIDTH];
  int quiet = finite;
  const double* rule = F64(A_RULES);
  for (int64_t q = 0; q < c->s[S_NRULE] && quiet; q++, rule += w)
    if (!(dot(rule, obs, w, I64(A_RULE_COLS) + q * w, I64(A_RULE_NCOLS)[q], 1) <= F64(A_RULE_BOUNDS)[q]))
      quiet = 0;
  return quiet;
}

/* Did the foot the phase waits for (NO_FOOT: none) land at this step, two or more steps into the phase? */
static int touched_down(const int64_t* is, const int* feet, int64_t step) {
  int landed[3] = {feet[0] && !is[I_FEET0], feet[1] && !is[I_FEET1], 0};
  return landed[is[I_TOUCH]] && step >= is[I_ENTRY_STEP] + 2;
}

/* fsm.advance for one row: the phase is left for its successor when its deadline passed or its foot
 * touched; a due segment is left for the next one's first phase at once where it switches immediately or
 * the phase never exits (a held pose), else when an exit of a cycle-end phase fires. Returns whether the
 * phase was left (the new one entered and the transition logged, with the centre of mass x `com`). */
static int advance(const Context* c, int64_t i, int64_t step, int64_t* is, double* ds, double now,
                   int touched, double com) {
  if (!(now >= ds[D_WAKE] || touched)) return 0;
  int64_t phase = is[I_PHASE], seg = I64(A_SEGMENT)[phase];
  int fired = now >= ds[D_DEADLINE] || touched;
  int sw = now >= ds[D_DUE] && (I64(A_SEG_IMMEDIATE)[seg] || I64(A_NEVER)[phase]
                                || (fired && I64(A_CYCLE_END)[phase]));
  if (!(fired || sw)) return 0;
  int64_t next = seg + 1 < c->s[S_S] ? seg + 1 : c->s[S_S] - 1;
  is[I_PHASE] = sw ? I64(A_SEG_FIRST)[next] : I64(A_SUCCESSOR)[phase];
  ds[D_ENTRY_TIME] = now;
  is[I_ENTRY_STEP] = step;
  if (sw) ds[D_SEG_START] = now;
  enter(c, i, is, ds, now);
  log_event(c, step, i, LOG_TRANSITION, is[I_PHASE], com);
  return 1;
}

/* The torques to the leg actuators: scaled by the segment's gain ramp, clipped as np.clip does (max then
 * min) when the run clips. */
static void actuate(const Context* c, const int64_t* is, double progress, double* tau, mjData* d) {
  const int64_t ntau = c->s[S_NTAU];
  if (c->s[S_RAMPS]) {
    const double* ramp = F64(A_SEG_GRAMP) + 2 * I64(A_SEGMENT)[is[I_PHASE]];
    double scale = ramp[0] + (ramp[1] - ramp[0]) * progress;
    for (int j = 0; j < ntau; j++) tau[j] *= scale;
  }
  for (int j = 0; j < ntau; j++) {
    if (c->s[S_CLIP]) {
      double lo = F64(A_CTRL_LOW)[j], hi = F64(A_CTRL_HIGH)[j];
      tau[j] = tau[j] < lo ? lo : tau[j];
      tau[j] = tau[j] > hi ? hi : tau[j];
    }
    d->ctrl[I64(A_LEG_CTRL)[j]] = tau[j];
  }
}

/* The effort integral: each leg joint's |velocity| added to the block, the block to the total every
 * EFFORT_RING control steps, when metrics' ring of them is summed. */
static void add_effort(const Context* c, double* ds, const double* obs, int64_t step) {
  const int64_t ntau = c->s[S_NEFFORT];
  double* total = ds + D_EFF_TOTAL;
  double* block = ds + D_EFF_BLOCK;
  for (int j = 0; j < ntau; j++) block[j] += fabs(obs[I64(A_EFFORT_COL)[j]]);
  if ((step + 1) % c->s[S_EFFORT_RING] == 0)
    for (int j = 0; j < ntau; j++) total[j] += block[j], block[j] = 0.0;
}

/* The recorded row of this control step: observation, torques, phase and blend. */
static void record_step(const Context* c, int64_t i, int64_t step, const double* obs, const double* tau,
                        int64_t phase, double blend) {
  const int64_t w = c->s[S_WIDTH], ntau = c->s[S_NTAU];
  int64_t at = step * c->s[S_N] + i;
  memcpy(F64(A_REC_OBS) + at * w, obs, w * sizeof(double));
  memcpy(F64(A_REC_TAU) + at * ntau, tau, ntau * sizeof(double));
  I64(A_REC_PHASE)[at] = phase;
  F64(A_REC_BLEND)[at] = blend;
}

/* One control step of simulation i at control step `step`: run.py's loop body for one row. */
static void control(const Context* c, int64_t i, int64_t step, const mjModel* m, mjData* d) {
  int64_t* is = I64(A_ISTATE) + i * I_COLS;
  double* ds = F64(A_DSTATE) + i * D_COLS;
  double* obs = F64(A_OBS) + i * c->s[S_WIDTH];
  const double now = (double)step * c->r[R_DT];
  const int64_t sensor = c->s[S_NQ] + c->s[S_NV];
  observe(c, i, d, obs);
  double progress = follow_ramps(c, i, is, ds, now);
  double blend, tau[MAX_TAU];
  int quiet = screens_quiet(c, obs, apply_law(c, i, is, ds, obs, now, tau, &blend));
  int feet[2];
  for (int f = 0; f < 2; f++) feet[f] = obs[sensor + I64(A_FOOT_COL)[f]] > 0;
  int moved = feet[0] != is[I_FEET0] || feet[1] != is[I_FEET1];
  int stop = 0;
  if (now >= ds[D_WAKE] || !quiet || moved) {
    if (advance(c, i, step, is, ds, now, touched_down(is, feet, step), obs[c->s[S_COM_COL]])) {
      if (c->s[S_RAMPS]) progress = segment_progress(c, is, ds, now);
      apply_law(c, i, is, ds, obs, now, tau, &blend); /* the new phase's law on the same row */
    }
    if (moved) {
      is[I_FEET0] = feet[0], is[I_FEET1] = feet[1];
      log_event(c, step, i, LOG_CONTACT, feet[0] | (feet[1] << 1), 0.0);
    }
    if (!quiet) stop = fell(c, obs);
  }
  actuate(c, is, progress, tau, d);
  add_effort(c, ds, obs, step);
  if (c->s[S_RECORD]) record_step(c, i, step, obs, tau, is[I_PHASE], blend);
  if (stop) { /* kept as the numpy loop leaves it: not stepped after the control step it fell at */
    is[I_STATUS] = FELL, is[I_STOP_STEP] = step;
    ((GetState)c->a[A_GET_STATE])(m, d, F64(A_FALL_STATE) + i * c->s[S_NSTATE], (int)c->s[S_STATE_SIG]);
  }
}

/* The mjcb_control callback. MuJoCo calls it from mj_forward, after the position and velocity stages:
 * d->sensordata then holds this state's sensors, while fsmtool's law reads those of the state before the
 * last substep (as mujoco.batch's outputs do), so they are kept in prevsens for the next call. */
void fsmtool_control(const mjModel* m, mjData* d) {
  const Context* c = &g_ctx;
  if (!g_armed || m->nuserdata < 2 || d->userdata[1] != c->r[R_TOKEN]) return;
  if (m->nq != c->s[S_NQ] || m->nv != c->s[S_NV] || m->nsensordata != c->s[S_NSENS] || m->nu != c->s[S_NU])
    return;
  double index = d->userdata[0];
  if (!(index >= 0 && index < (double)c->s[S_N])) return;
  int64_t i = (int64_t)index;
  int64_t* is = I64(A_ISTATE) + i * I_COLS;
  if (is[I_STATUS] != RUNNING) return;
  int64_t call = is[I_CALLS]++;
  if (call % c->s[S_NFORWARD]) return; /* a Runge-Kutta stage within one step */
  int64_t substep = call / c->s[S_NFORWARD];
  if (substep % c->s[S_K] == 0 && substep / c->s[S_K] < c->s[S_NCONTROL])
    control(c, i, substep / c->s[S_K], m, d);
  memcpy(F64(A_PREVSENS) + i * c->s[S_SENS_STRIDE], d->sensordata, c->s[S_NSENS] * sizeof(double));
}

/* ---- Python side: configure (with every table checked), arm, disarm. ---- */

static PyObject* names_tuple(const char** names, int count) {
  PyObject* t = PyTuple_New(count);
  for (int k = 0; k < count; k++) PyTuple_SET_ITEM(t, k, PyUnicode_FromString(names[k]));
  return t;
}

static int read_buffer(PyObject* obj, Py_buffer* view, Py_ssize_t count, Py_ssize_t itemsize,
                       const char* what) {
  if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS) < 0) return -1;
  if (view->len != count * itemsize) {
    PyErr_Format(PyExc_ValueError, "%s: %zd bytes, expected %zd", what, view->len, count * itemsize);
    PyBuffer_Release(view);
    return -1;
  }
  return 0;
}

#define REFUSE(...) do { PyErr_Format(PyExc_ValueError, __VA_ARGS__); return -1; } while (0)

static int check_index(const Context* c, int name, int64_t count, int64_t low, int64_t high) {
  const int64_t* v = (const int64_t*)c->a[name];
  for (int64_t k = 0; k < count; k++)
    if (v[k] < low || v[k] >= high)
      REFUSE("table %s[%lld] = %lld is out of range [%lld, %lld)", POINTER_NAMES[name], (long long)k,
             (long long)v[k], (long long)low, (long long)high);
  return 0;
}

static int check_finite(const Context* c, int name, int64_t count) {
  const double* v = (const double*)c->a[name];
  for (int64_t k = 0; k < count; k++)
    if (!isfinite(v[k]))
      REFUSE("table %s[%lld] = %g is not finite", POINTER_NAMES[name], (long long)k, v[k]);
  return 0;
}

static int check_tables(const Context* c) {
  const int64_t* s = c->s;
  if (s[S_N] < 1 || s[S_P] < 1 || s[S_S] < 1 || s[S_K] < 1 || s[S_NCONTROL] < 0 || s[S_EFFORT_RING] < 1)
    REFUSE("sizes out of range (n %lld, phases %lld, segments %lld, k %lld)", (long long)s[S_N],
           (long long)s[S_P], (long long)s[S_S], (long long)s[S_K]);
  if (s[S_NFORWARD] != 1 && s[S_NFORWARD] != 4)
    REFUSE("%lld forward calls per step: fsmtool's native step knows 1 and 4", (long long)s[S_NFORWARD]);
  if (s[S_WIDTH] < s[S_NQ] + s[S_NV] + s[S_NSENS] + 2 || s[S_WIDTH] > MAX_WIDTH)
    REFUSE("observation width %lld does not hold the state and sensors", (long long)s[S_WIDTH]);
  if (s[S_NRULE] < 0 || s[S_NRULE] > MAX_RULES || s[S_NNONFOOT] < 0) REFUSE("bad number of fall rules");
  if (s[S_COM_COL] < 0 || s[S_COM_COL] >= s[S_WIDTH]) REFUSE("centre-of-mass column out of range");
  if (s[S_SENS_STRIDE] < s[S_NSENS]) REFUSE("sensor rows of %lld numbers are too short", (long long)s[S_SENS_STRIDE]);
  if (s[S_NSTATE] < s[S_NQ] + s[S_NV]) REFUSE("a state row of %lld numbers is too short", (long long)s[S_NSTATE]);
  /* the pitch and roll are observation columns: a jointed root's qpos, a free root's derived columns */
  if (s[S_PITCH_Q] < 0 || s[S_PITCH_Q] >= s[S_WIDTH] || s[S_ROOT_Z] < 0 || s[S_ROOT_Z] >= s[S_NQ]
      || s[S_ROLL_Q] < -1 || s[S_ROLL_Q] >= s[S_WIDTH])
    REFUSE("pitch, roll or height index out of range");
  if (s[S_FREE_QUAT] >= 0 && (s[S_FREE_QUAT] + 4 > s[S_NQ] || s[S_FREE_OMEGA] < s[S_NQ]
                              || s[S_FREE_OMEGA] + 3 > s[S_NQ] + s[S_NV]
                              || s[S_FREE_COL] < s[S_NQ] + s[S_NV] + s[S_NSENS] + 2
                              || s[S_FREE_COL] + 6 > s[S_WIDTH]))
    REFUSE("free root columns out of range");
  if (s[S_NTAU] < 1 || s[S_NTAU] > MAX_TAU)
    REFUSE("%lld torques: fsmtool's native step drives 1 to %d", (long long)s[S_NTAU], MAX_TAU);
  if (s[S_NEFFORT] < 1 || s[S_NEFFORT] > MAX_EFFORT || s[S_NEFFORT] > s[S_NTAU])
    REFUSE("%lld leg channels: fsmtool's native step counts the effort of 1 to %d", (long long)s[S_NEFFORT],
           MAX_EFFORT);
  const int64_t ntau = s[S_NTAU];
  int64_t np = s[S_N] * s[S_P], sensor = s[S_NQ] + s[S_NV];
  if (check_index(c, A_SUCCESSOR, s[S_P], 0, s[S_P]) || check_index(c, A_SEGMENT, s[S_P], 0, s[S_S])
      || check_index(c, A_SEG_FIRST, s[S_S], 0, s[S_P]) || check_index(c, A_TOUCH_FOOT, s[S_P], 0, 3)
      || check_index(c, A_TIMED, s[S_P], 0, 2) || check_index(c, A_NEVER, s[S_P], 0, 2)
      || check_index(c, A_CYCLE_END, s[S_P], 0, 2) || check_index(c, A_RAMPED, s[S_P], 0, 2)
      || check_index(c, A_SEG_IMMEDIATE, s[S_S], 0, 2) || check_index(c, A_LEG_CTRL, ntau, 0, s[S_NU])
      || check_index(c, A_FOOT_COL, 2, 0, s[S_NSENS]) || check_index(c, A_EFFORT_COL, s[S_NEFFORT], 0, s[S_WIDTH])
      || check_index(c, A_NONFOOT_COL, s[S_NNONFOOT], sensor, sensor + s[S_NSENS])
      || check_index(c, A_ANKLE_Z_COL, 2, sensor, sensor + s[S_NSENS])
      || check_index(c, A_GAIN_COLS, np * s[S_WIDTH], 0, s[S_WIDTH])
      || check_index(c, A_GAIN_NCOLS, np, 0, s[S_WIDTH] + 1)
      || check_index(c, A_RULE_COLS, s[S_NRULE] * s[S_WIDTH], 0, s[S_WIDTH])
      || check_index(c, A_RULE_NCOLS, s[S_NRULE], 0, s[S_WIDTH] + 1))
    return -1;
  if (check_finite(c, A_GAINS, np * ntau * s[S_WIDTH]) || check_finite(c, A_RULES, s[S_NRULE] * s[S_WIDTH])
      || check_finite(c, A_CTRL_LOW, ntau) || check_finite(c, A_CTRL_HIGH, ntau))
    return -1;
  const double* dur = F64(A_DURATIONS);
  for (int64_t k = 0; k < np; k++)
    if (!(dur[k] >= 0) || isnan(dur[k])) REFUSE("table durations[%lld] = %g is not a duration", (long long)k, dur[k]);
  for (int64_t k = 0; k < 2 * s[S_S]; k++)
    if (!isfinite(F64(A_SEG_GRAMP)[k])) REFUSE("table seg_gain_ramp[%lld] is not finite", (long long)k);
  for (int64_t k = 0; k < s[S_NRULE]; k++)
    if (isnan(F64(A_RULE_BOUNDS)[k])) REFUSE("table rule_bounds[%lld] is NaN", (long long)k);
  for (int64_t p = 0; p < s[S_P]; p++)
    if (I64(A_RAMPED)[p] && !isfinite(F64(A_SEG_DRAMP)[2 * I64(A_SEGMENT)[p]]))
      REFUSE("phase %lld ramps its duration but its segment has no ramp", (long long)p);
  for (int64_t k = 0; k < s[S_N]; k++) {
    const int64_t* is = I64(A_ISTATE) + k * I_COLS;
    if (is[I_PHASE] < 0 || is[I_PHASE] >= s[S_P] || is[I_TOUCH] < 0 || is[I_TOUCH] > NO_FOOT)
      REFUSE("simulation %lld starts in phase %lld (of %lld)", (long long)k, (long long)is[I_PHASE],
             (long long)s[S_P]);
  }
  return 0;
}

static PyObject* configure(PyObject* self, PyObject* args) {
  PyObject *scalars, *reals, *pointers;
  if (!PyArg_ParseTuple(args, "OOO", &scalars, &reals, &pointers)) return NULL;
  if (g_armed) {
    PyErr_SetString(PyExc_RuntimeError, "the native step is armed by another run");
    return NULL;
  }
  Py_buffer sv, rv, pv;
  if (read_buffer(scalars, &sv, S_COUNT, 8, "scalars") < 0) return NULL;
  if (read_buffer(reals, &rv, R_COUNT, 8, "reals") < 0) { PyBuffer_Release(&sv); return NULL; }
  if (read_buffer(pointers, &pv, A_COUNT, 8, "pointers") < 0) {
    PyBuffer_Release(&sv), PyBuffer_Release(&rv);
    return NULL;
  }
  Context c;
  memcpy(c.s, sv.buf, sizeof c.s);
  memcpy(c.r, rv.buf, sizeof c.r);
  memcpy(c.a, pv.buf, sizeof c.a);
  PyBuffer_Release(&sv), PyBuffer_Release(&rv), PyBuffer_Release(&pv);
  for (int k = 0; k < A_COUNT; k++) {
    int optional = (k >= A_REC_OBS && k <= A_REC_BLEND && !c.s[S_RECORD])
                   || (k == A_FREE_REST && c.s[S_FREE_QUAT] < 0);
    if (!c.a[k] && !optional && !(k == A_NONFOOT_COL && c.s[S_NNONFOOT] == 0)) {
      PyErr_Format(PyExc_ValueError, "table %s is missing", POINTER_NAMES[k]);
      return NULL;
    }
  }
  if (check_tables(&c) < 0) return NULL;
  g_ctx = c;
  g_configured = 1;
  Py_RETURN_NONE;
}

static PyObject* set_armed(PyObject* self, PyObject* arg) {
  int on = PyObject_IsTrue(arg);
  if (on < 0) return NULL;
  if (on && !g_configured) {
    PyErr_SetString(PyExc_RuntimeError, "the native step has no tables");
    return NULL;
  }
  g_armed = on;
  Py_RETURN_NONE;
}

static PyObject* release(PyObject* self, PyObject* unused) {
  g_armed = 0;
  g_configured = 0;
  memset(&g_ctx, 0, sizeof g_ctx);
  Py_RETURN_NONE;
}

static PyObject* callback_address(PyObject* self, PyObject* unused) {
  return PyLong_FromVoidPtr((void*)&fsmtool_control);
}

static PyMethodDef methods[] = {
  {"configure", configure, METH_VARARGS, "configure(scalars, reals, pointers): check and keep the tables."},
  {"set_armed", set_armed, METH_O, "set_armed(on): the callback acts only while armed."},
  {"release", release, METH_NOARGS, "release(): disarm and forget the tables."},
  {"callback_address", callback_address, METH_NOARGS, "Address of the mjcb_control function."},
  {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_step", "fsmtool's native control step.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__step(void) {
  PyObject* mod = PyModule_Create(&module);
  if (!mod) return NULL;
  PyModule_AddObject(mod, "SCALARS", names_tuple(SCALAR_NAMES, S_COUNT));
  PyModule_AddObject(mod, "REALS", names_tuple(REAL_NAMES, R_COUNT));
  PyModule_AddObject(mod, "POINTERS", names_tuple(POINTER_NAMES, A_COUNT));
  PyModule_AddObject(mod, "ICOLS", names_tuple(ICOL_NAMES, I_COLS));
  PyModule_AddObject(mod, "DCOLS", names_tuple(DCOL_NAMES, 8));
  PyModule_AddIntConstant(mod, "D_COLS", D_COLS);
  PyModule_AddIntConstant(mod, "D_EFF_TOTAL", D_EFF_TOTAL);
  PyModule_AddIntConstant(mod, "D_EFF_BLOCK", D_EFF_BLOCK);
  PyModule_AddIntConstant(mod, "LOG_COLS", LOG_COLS);
  PyModule_AddIntConstant(mod, "RUNNING", RUNNING);
  PyModule_AddIntConstant(mod, "FELL", FELL);
  PyModule_AddIntConstant(mod, "STOPPED", STOPPED);
  PyModule_AddIntConstant(mod, "LOG_TRANSITION", LOG_TRANSITION);
  PyModule_AddIntConstant(mod, "LOG_CONTACT", LOG_CONTACT);
  PyModule_AddIntConstant(mod, "MAX_TAU", MAX_TAU);
  PyModule_AddIntConstant(mod, "MAX_EFFORT", MAX_EFFORT);
  return mod;
}
