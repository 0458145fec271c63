"""The one home of every bound on a number a file or the command line can give (schemas use the same).

Every bound is finite so that nothing downstream (feasibility, the interpreter, MuJoCo) meets an inf, a
nan or a value whose square overflows. tests/test_limits.py checks that schemas/*.json state these very
numbers. Each bound says why it is where it is; values are SI unless the name says otherwise.
"""

from __future__ import annotations

import math

# -- time ------------------------------------------------------------------------------------------------
# Longest run: an hour of simulated time is far beyond any gait experiment and keeps a run finite
# (file durations, composite `until`, push times, the CLI's --duration).
MAX_DURATION = 3600.0  # [s]
# Shortest state, push or push period: 10 ms is 20 physics steps of the bundled model (0.5 ms) and at
# least one control step at any control rate up to 100 Hz; shorter times are below what the interpreter
# can resolve and only make lists of events explode (a push `every: 1e-300`).
MIN_TIME = 0.01  # [s]

# -- gains and feedback ----------------------------------------------------------------------------------
# PD gains: 30x the stiffest shipped gain (kp 338 knee, 1000 in tests); beyond that the explicit
# integration at 0.5 ms is unstable for any limb of the bundled model anyway.
MAX_KP = 10_000.0  # [N m/rad]
MAX_KD = 1_000.0  # [N m s/rad]
# A composite's factor on every kp and kd: from a hundredth to a hundredfold.
MIN_GAIN_SCALE = 0.01  # [-]
MAX_GAIN_SCALE = 100.0  # [-]
# Key-pose angles: a full turn either way. The schema states it in degrees, the file's largest unit;
# a radians file is held to the same turn (2 pi) by the loader.
MAX_ANGLE_DEG = 360.0  # [deg]
MAX_ANGLE = math.radians(MAX_ANGLE_DEG)  # [rad]
# SIMBICON balance gains cd [rad/m], cv [rad s/m]: SIMBICON's own are 0-2.2; 1000 deg per metre
# (17.5 rad/m) is eight times that. Stated in degrees like the angles.
MAX_BALANCE_DEG = 1000.0  # [deg/m], [deg s/m]
MAX_BALANCE = math.radians(MAX_BALANCE_DEG)  # [rad/m], [rad s/m]
# The torso's world angles (pitch, and roll on a 3D body): past this the biped is falling. The fall rule
# (fsmtool/sim/falls.py, the native step with it) and the bound on a torso target (fsmtool/check/).
MAX_TORSO_TILT = 1.0  # [rad] 57 degrees

# -- feasibility overrides -------------------------------------------------------------------------------
MIN_VELOCITY_LIMIT = 0.1  # [rad/s] slower than that no gait moves a joint at all
MAX_VELOCITY_LIMIT = 1000.0  # [rad/s] 40x a sprinter's knee: effectively "no limit"
MAX_GROUND_TOLERANCE = 0.5  # [m] a foot half a metre into the ground is through it
MAX_SUPPORT_MARGIN = 0.5  # [m] more than the biped's leg length beyond the foot is no support

# -- a machine's own model binding and physics (the `model:` mapping, `physics:`) ----------------------
MIN_TIMESTEP = 0.0001  # [s] 0.1 ms: finer buys nothing for a biped and costs 5x the bundled model's time
MAX_TIMESTEP = 0.01  # [s] 10 ms: coarser and contacts and PD servos go unstable
MAX_JOINT_OFFSET = 6.3  # [rad] a joint's zero-pose offset: just over a full turn (2 pi)
# A held joint's target (and a start pose's angle) is a model joint angle: bounded like an offset, a full
# turn either way.
MAX_HELD_TARGET = MAX_JOINT_OFFSET  # [rad]
MAX_STATED_JOINTS = 100  # held or passive joints of a binding: the model has at most 100 joints
# A start height: a standing adult's pelvis is at 1 m; 5 m is a drop no biped model lands from upright.
MAX_START_HEIGHT = 5.0  # [m]
# A joint axis' tilt from fsmtool's axis: CMU's tilted hinges are within 0.5 degree, dm_control's humanoid's
# ankle_x turns about (1, 0, 0.5), 0.47 rad from +x; 0.5 rad (29 degrees, cos 0.5 = 0.88) is the most a
# hinge can be off and still be read as turning mostly about fsmtool's axis.
MAX_AXIS_TOLERANCE = 0.5  # [rad]
# A free root's turn about +z at load: half a turn either way reaches every heading. Stated in degrees
# like the key-pose angles; a radians file is held to pi by the binding's checks.
MAX_TURN_DEG = 180.0  # [deg]
MAX_TURN = math.radians(MAX_TURN_DEG)  # [rad]
MAX_MJCF_BYTES = 16 * 1024 * 1024  # [bytes] a bound MJCF file (dm_control's walker is 2 kB; meshes are apart)

# -- scenarios -------------------------------------------------------------------------------------------
# A push: 10 kN is more than ten times the biped's weight (88 kg); more is a launch, not a push.
MAX_PUSH_FORCE = 10_000.0  # [N]
MAX_PUSHES = 100  # push entries in a scenario (each may repeat)
# A push's horizontal direction, counter-clockwise from forward seen from above: a full turn either way
# (-90 and 270 are both the right); more turns say nothing more and only hide a typo.
MAX_PUSH_ANGLE_DEG = 360.0  # [deg]
# Occurrences of one push at most: an hour of repeats at the shortest period; Push.times never lists more.
MAX_PUSH_REPEATS = round(MAX_DURATION / MIN_TIME)
MAX_TERRAIN = 100  # terrain changes in a scenario
MIN_FRICTION = 0.01  # [-] below wet ice (~0.02)
MAX_FRICTION = 10.0  # [-] far beyond rubber on concrete (~1)
MAX_START_NOISE = 0.3  # [rad] 17 degrees of random start offsets: a thrown-together pose
# Balls
MIN_BALL_MASS = 0.01  # [kg] a table-tennis ball is 2.7 g; lighter is no perturbation
MAX_BALL_MASS = 100.0  # [kg] more than the biped
MIN_BALL_SPEED = 0.1  # [m/s] the throw must reach the biped
MAX_BALL_SPEED = 50.0  # [m/s] a fast baseball
MIN_BALL_HEIGHT = 0.05  # [m] above the ground: a ball at the feet
MAX_BALL_HEIGHT = 3.0  # [m] well above the torso (1.2 m)
MIN_BALL_RADIUS = 0.01  # [m]
MAX_BALL_RADIUS = 0.5  # [m]
MAX_BALLS = 20
# Terrain
MIN_TERRAIN_X = -40.0  # [m] behind the start (a biped pushed backwards)
MAX_TERRAIN_X = 1000.0  # [m] farther than the biped walks in an hour at 0.25 m/s
MAX_STEP_HEIGHT = 1.0  # [m] a step up or down of the biped's leg length
MAX_SLOPE_DEG = 30.0  # [deg] steeper than any walkable ramp

# -- command-line options (fsmtool/cli/options.py checks them, naming the option) -----------------------
# A control period of at most 10 ms (100 Hz) keeps every state and push (>= MIN_TIME) at least one
# control step long.
MAX_CONTROL_DT = MIN_TIME  # [s]
MAX_SEED = 2**32 - 1  # seeds are non-negative (numpy refuses -1); 32 bits are plenty and print short
MAX_PLAYBACK_SPEED = 100.0  # [-] `view --speed`: beyond that the viewer shows one frame per second of walk
# A gain search: a checkpoint keeps every generation's costs (CMA-ES replays them on resume), so these
# also bound a checkpoint's size (fsmtool/optimize/resume.py MAX_SEARCH_CHECKPOINT_BYTES holds the worst).
MAX_GENERATIONS = 1000  # hours of search at any population: more is a new search from best.yaml
MAX_POPULATION = 256  # [candidates per generation] 16 batches of the default 16
MAX_SIGMA = 5.0  # [-] log-gain units: a step of exp(5), a factor of 150, is beyond any gain range
MAX_GAIN_RANGE = 100.0  # [-] each gain within [k0/100, 100 k0]: wider spans kp 3 to 30 000 from kp 300
MAX_SPEED = 10.0  # [m/s] `--min-speed`: faster than Usain Bolt's average

MAX_SEGMENTS = 100  # segments of a composite's schedule

# -- search files (kind: search; fsmtool/load/search.py) ------------------------------------------------
MAX_PARAMETERS = 64  # searched numbers: every gain, target, duration and balance term of a 4-state machine
MAX_SCENARIOS = 16  # scenarios in a training or held-out set: each costs one batch per generation
# scenarios of a set in all, its files and its drawn entries' draws: each is one batch (its own model) per
# generation, and a checkpoint's record counts its falls in them (at most 32, search-checkpoint schema)
MAX_SET_SCENARIOS = 32
MAX_DRAW_IMPULSE = 500.0  # [N s] a drawn push's impulse: 2500 N for 0.2 s, beyond any gait's hold
MAX_DIRECTIONS = 8  # equally spaced ways a drawn push may come from
MIN_SPACING, MAX_SPACING = 0.2, 20.0  # [m] between two changes of a drawn course
# A search's evaluations (generations x population): each is a row of the checkpoint and of history.csv,
# which bounds the checkpoint (fsmtool/optimize/resume.py MAX_SEARCH_CHECKPOINT_BYTES holds the worst).
MAX_EVALUATIONS = 10_000
MAX_WEIGHT = 1e6  # [-] of a term: a million times another is already "only this term"
MAX_PARAMETER_VALUE = MAX_KP  # the largest number a parameter's bound may state (a kp; times are smaller)
MAX_ALLOWANCE = 100.0  # [m] a stand's drift allowance: farther is walking

# -- names -----------------------------------------------------------------------------------------------
# A machine's, composite's or scenario's name is a file-name-safe word: it names the output folder
# runs/<name>, so no separator, no leading dot, no "..", no space or control character, 1-64 characters.
# (?!\n) before $: Python's $ (jsonschema searches with re) also matches before a final newline.
NAME_PATTERN = r"^(?!.*[.][.])[A-Za-z0-9][A-Za-z0-9_.-]{0,63}(?!\n)$"
MAX_NAME_LENGTH = 64  # [characters] of a state's name (and `next`, `initial`): messages quote it
# A state's name (and `next`, `initial`): a word of letters, digits, '_' and '-', not starting with '-'
# (a CSV formula or an option), without '.' (it separates the parts of a search path, states.NAME.duration),
# space or any control character (a name is printed in summaries, timeseries.csv and the report). Its
# length is the schema's minLength and maxLength (MAX_NAME_LENGTH), so an empty or a long name gets one
# finding, not two.
STATE_NAME_PATTERN = r"^([A-Za-z0-9_][A-Za-z0-9_-]*)?(?!\n)$"

# -- run folders read back (fsmtool compare; fsmtool/analysis/folder.py) --------------------------------
# A run folder is as untrusted as any file. Its figures are held to bounds far beyond any run within
# MAX_DURATION and far enough inside a float's range that no difference, ratio or percentage compare
# takes of two of them can overflow.
MAX_RUN_DISTANCE = 1e6  # [m] |distance_m|: 1000 km, 280 m/s for an hour
MAX_RUN_SPEED = 1e4  # [m/s] |mean_speed_mps|
MAX_RUN_EFFORT = 1e12  # [rad] sum_abs_joint_velocity: 3e8 rad/s for an hour
MAX_RECORDED = 1e6  # [m, m/s, rad, N m] |any value| timeseries.npz records (com, speeds, angles, torques)
# Arrays in a timeseries.npz: simulate writes 15; more is refused from the zip's end-of-directory record
# before any member is parsed (walking 100 000 empty members took compare 14 s).
MAX_NPZ_MEMBERS = 64


def finite_within(value: object, low: float, high: float) -> bool:
    """Whether ``value`` is a real number (not a bool) in [low, high] (nan and inf never are)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return False
    return low <= value <= high
