/* fsmtool's quiet control step in C: a MuJoCo control callback that only indexes the compiled Program's
 * tables (numpy arrays Python hands over, module.c). Per simulation and control step: the observation row,
 * the phase's gain matrix, the FSM's exits and switches by table lookup, the fall screens, the effort, and
 * a log of every transition and contact change for Python to replay into the metrics. A fallen simulation
 * keeps the state it fell in (mj_getState, passed in as a pointer: nothing is linked) and is left alone.
 * Nothing allocates; a simulation is found from mjData.userdata = {index, token}, so a callback that
 * meets another model's data does nothing. */
#include "step.h"

Context g_ctx;
int g_configured = 0;
volatile int g_armed = 0;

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
