/* fsmtool's native control step, its Python module: the names of the tables' lists (fsmtool/native/
 * tables.py packs them in this order), the tables checked before the callback is armed (every index in
 * range, every number finite), and the calls Python makes: configure, set_armed, release,
 * callback_address. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "step.h"

static const char* SCALAR_NAMES[] = {
  "n", "P", "S", "width", "nq", "nv", "nsens", "nu", "k", "nforward", "n_control", "n_rule", "n_nonfoot",
  "has_blends", "ramps", "clip", "record", "log_capacity", "pitch_qpos", "height_qpos", "effort_ring", "com_col",
  "nstate", "state_sig", "prevsens_stride", "n_tau", "roll_qpos", "n_effort", "free_quat", "free_omega",
  "free_col"};
static const char* REAL_NAMES[] = {
  "dt", "time_tolerance", "token", "pitch_sign", "pitch_offset", "height_qpos0", "hip_height", "lever_forward",
  "lever_up", "fall_hip", "fall_pitch", "roll_sign", "roll_offset"};
static const char* POINTER_NAMES[] = {
  "gains", "durations", "successor", "segment", "touch_foot", "timed", "never", "cycle_end", "ramped",
  "seg_end", "seg_immediate", "seg_first", "seg_duration_ramp", "seg_gain_ramp", "rules", "rule_bounds",
  "leg_ctrl", "ctrl_low", "ctrl_high", "foot_col", "effort_col", "nonfoot_col", "ankle_z_col", "istate",
  "dstate", "prevsens", "obs", "log", "log_com", "log_count", "fall_state", "get_state", "gain_cols",
  "gain_ncols", "rule_cols", "rule_ncols", "rec_obs", "rec_tau", "rec_phase", "rec_blend", "free_rest"};
static const char* ICOL_NAMES[] = {"phase", "entry_step", "touch_foot", "status", "stop_step", "calls",
                                   "feet0", "feet1"};
static const char* DCOL_NAMES[] = {"entry_time", "segment_start", "duration", "deadline", "due_time",
                                   "wake", "effort_total", "effort_block"};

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
