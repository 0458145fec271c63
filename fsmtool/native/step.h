/* fsmtool's native control step: what the callback (step.c) and the Python module (module.c) share.
 *
 * The tables' layout: the integer and real scalars, the arrays by name, the columns of the per-simulation
 * state rows, and the Context that holds their addresses. The names of each list, in the same order,
 * are in module.c (what Python reads to pack them). */
#ifndef FSMTOOL_STEP_H
#define FSMTOOL_STEP_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include <mujoco/mjdata.h>
#include <mujoco/mjmodel.h>

#ifndef M_PI  /* glibc defines it only with _GNU_SOURCE (which Python.h sets); this is its value */
#define M_PI 3.14159265358979323846
#endif

/* Integer scalars, in the order of SCALARS. */
enum {
  S_N, S_P, S_S, S_WIDTH, S_NQ, S_NV, S_NSENS, S_NU, S_K, S_NFORWARD, S_NCONTROL, S_NRULE, S_NNONFOOT,
  S_HAS_BLENDS, S_RAMPS, S_CLIP, S_RECORD, S_LOGCAP, S_PITCH_Q, S_ROOT_Z, S_EFFORT_RING, S_COM_COL,
  S_NSTATE, S_STATE_SIG, S_SENS_STRIDE, S_NTAU, S_ROLL_Q, S_NEFFORT, S_FREE_QUAT, S_FREE_OMEGA, S_FREE_COL,
  S_COUNT
};

/* Real scalars, in the order of REALS. */
enum {
  R_DT, R_TOL, R_TOKEN, R_PITCH_SIGN, R_PITCH_OFFSET, R_ROOT_Z0, R_HIP_HEIGHT, R_LEVER_FWD, R_LEVER_UP,
  R_FALL_HIP, R_FALL_PITCH, R_ROLL_SIGN, R_ROLL_OFFSET, R_COUNT
};

/* Arrays, in the order of POINTERS: (name, element kind, element count as a product of scalars). */
enum {
  A_GAINS, A_DURATIONS, A_SUCCESSOR, A_SEGMENT, A_TOUCH_FOOT, A_TIMED, A_NEVER, A_CYCLE_END, A_RAMPED,
  A_SEG_END, A_SEG_IMMEDIATE, A_SEG_FIRST, A_SEG_DRAMP, A_SEG_GRAMP, A_RULES, A_RULE_BOUNDS, A_LEG_CTRL,
  A_CTRL_LOW, A_CTRL_HIGH, A_FOOT_COL, A_EFFORT_COL, A_NONFOOT_COL, A_ANKLE_Z_COL, A_ISTATE, A_DSTATE,
  A_PREVSENS, A_OBS, A_LOG, A_LOG_COM, A_LOG_COUNT, A_FALL_STATE, A_GET_STATE, A_GAIN_COLS, A_GAIN_NCOLS,
  A_RULE_COLS, A_RULE_NCOLS, A_REC_OBS, A_REC_TAU, A_REC_PHASE, A_REC_BLEND, A_FREE_REST, A_COUNT
};

/* Columns of the per-simulation state rows. Every row a simulation writes at each control step (these,
 * prevsens, obs) fills whole 64-byte cache lines of its own: the batch's threads run neighbouring
 * simulations at once, and rows sharing a line would pass it between the cores at every step. */
enum { I_PHASE, I_ENTRY_STEP, I_TOUCH, I_STATUS, I_STOP_STEP, I_CALLS, I_FEET0, I_FEET1, I_COLS };
/* The torques: a planar body's 6 or a 3D one's 12 leg channels, then its held joints' servos. The effort
 * integral and its block take MAX_EFFORT columns each: the leg channels only. */
#define MAX_TAU 64
#define MAX_EFFORT 12
enum { D_ENTRY_TIME, D_SEG_START, D_DURATION, D_DEADLINE, D_DUE, D_WAKE, D_EFF_TOTAL,
       D_EFF_BLOCK = D_EFF_TOTAL + MAX_EFFORT, D_COLS = 32 };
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

extern Context g_ctx;  /* the tables of the run the callback serves (step.c) */
extern int g_configured;
extern volatile int g_armed;

void fsmtool_control(const mjModel* m, mjData* d);

static inline double clamp01(double x) { /* numpy's minimum(maximum(x, 0), 1): NaN stays NaN */
  x = (x < 0.0) ? 0.0 : x;
  return (x > 1.0) ? 1.0 : x;
}

static inline double upto1(double x) { return (x > 1.0) ? 1.0 : x; } /* np.minimum(x, 1.0) */

#define I64(name) ((int64_t*)c->a[name])
#define F64(name) ((double*)c->a[name])

#endif
