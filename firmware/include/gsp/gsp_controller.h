/*
 * gsp_controller.h: the controller step of the dual-stage Gough-Stewart
 * platform (E1500 below, M600 above) for a platform controller's firmware.
 *
 * Each control tick, give it what the machine measures and the reference
 * (plate 1's commanded motion, plate 2's goal in the world); it returns the
 * twelve leg forces to command. Two inputs: the twelve leg lengths as the
 * legs' encoders measure them (gsp_controller_step_legs: forward kinematics
 * and a state estimator inside), or the plates' world poses and pose rates
 * where motion reference units measure them (gsp_controller_step). Either
 * runs the lab's dual stage or the M600 alone on a ship's deck
 * (gsp_mounting). The numerical core is the same code the host runtime
 * (gsp::controllerStep) runs, compiled in double precision
 * (gsp_controller_step; a Cortex-M7's double-precision FPU) or in single
 * precision (gsp_controller_step_f; a Cortex-M4F). See docs/model.md
 * sections 6-7 for the model and the laws.
 *
 * Units are SI throughout: m, rad, s, kg, N. Angles are never degrees.
 *
 * Frames and poses. The world is inertial, z up. A pose is six numbers
 * (x, y, z, alpha, beta, gamma): the position of the plate's centre in its
 * reference frame (m), then the angles (rad) of R = Rx(alpha) Ry(beta)
 * Rz(gamma). A pose rate is the time derivative of those six numbers (m/s,
 * and rad/s of the angles themselves, not the angular velocity vector); an
 * acceleration likewise (m/s^2, rad/s^2). Every pose in this header is in
 * the world frame. Leg forces are in N, positive when they extend the leg,
 * ordered legs 1-6 of the lower stage (E1500), then legs 1-6 of the upper
 * stage (M600).
 *
 * Parameters. Each stage is described by the 256-number parameter array of
 * the generated kernels (layout in generated/gsp_kernels.h, namespace
 * gsp::gen::layout): joint positions, bodies' inertial parameters, gravity
 * and, for the upper stage, its mount on plate 1 (entries 244-255: rotation
 * row-major, then translation), which this controller reads from there. The
 * host runtime fills them from a robot file (gsp::StageModel::param, and
 * gsp::DualStageModel::upper.param for the mounted upper stage).
 *
 * Memory, errors, threads. No heap, no exceptions, no RTTI, no global or
 * static state, no locks: the only state is the caller-owned
 * gsp_controller_state (gsp_encoder_state for the encoder input), which
 * also holds the step's workspace (scratch, 7 kB in double, 3.5 kB in
 * float). Either step's worst stack depth, which the firmware build's
 * gsp_firmware_figures target prints (README.md, Firmware), is at most
 * 3.9 kB in double on a Cortex-M7 and 2.3 kB in float on a Cortex-M4F
 * (GCC 12, -O2); give the calling task that much stack beyond its own. Calls on different states may run
 * concurrently (other threads, interrupts); one state must not be used by
 * two calls at once. The configuration is only read and may be shared. Math
 * comes from libm only (sin, cos, atan2, asin, sqrt).
 *
 * Limits. Each stage's gsp_stage_limits in the configuration (stroke,
 * force limit, condition-number limit) are checked every step, as the host
 * controller checks them; a step that breaks one returns its kind and
 * leaves the stage, leg, value and limit in the state's fault.
 *
 * Safe output. Whenever a step returns anything but GSP_OK, leg_forces
 * receives the state's safe output instead: the last good leg forces, held
 * (before the first good step, the forces that hold the poses given to
 * gsp_controller_init still). The only exception is GSP_BAD_ARGUMENT for a
 * null pointer or a state that gsp_controller_init did not prepare, where
 * nothing is written. The caller decides how long to hold before stopping
 * the machine.
 */
#ifndef GSP_CONTROLLER_H
#define GSP_CONTROLLER_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Fixed 32-bit integers rather than enum types in the structs and return
   values, so that the layout does not depend on the compiler's enum size
   (arm-none-eabi-gcc uses short enums by default). */
typedef int32_t gsp_status;
enum {
  GSP_OK = 0,
  GSP_BAD_MEASUREMENT = 1, /* a measured value is NaN or infinite */
  GSP_BAD_REFERENCE = 2,   /* a reference or goal value is NaN or infinite */
  GSP_UNREACHABLE = 3,     /* the model cannot take the measured poses (no real leg configuration) */
  GSP_SINGULAR = 4,        /* a stage's J_d is singular at the measured pose */
  GSP_NOT_FINITE = 5,      /* a result came out NaN or infinite (e.g. plate 2 at beta = +-pi/2, where
                              angle rates are undefined, or an overflow) */
  GSP_BAD_ARGUMENT = 6,    /* a null pointer, an unknown law, a non-finite or out-of-range configuration
                              value, or a state gsp_controller_init did not prepare or prepared
                              for the other mounting */
  /* The configuration's limits (gsp_stage_limits), checked every step before
     the law runs (strokes) or on its result (condition, forces); the state's
     fault says which stage and leg, the value and the limit. */
  GSP_LEG_TOO_SHORT = 7, /* a measured pose puts a leg below its stroke (value: the length, m) */
  GSP_LEG_TOO_LONG = 8,  /* ... above its stroke */
  GSP_NEAR_SINGULAR = 9, /* cond_2(J_d) at a measured pose may exceed max_condition (value: the bound
                            that decided, within 0.7 % of the exact condition number) */
  GSP_FORCE_LIMIT = 10,  /* a commanded leg force beyond force_limit (value: the force, N) */
  /* The encoder-input step only: forward kinematics of a stage's measured
     lengths did not reach kinematics_tolerance within kinematics_iterations
     Newton steps (value: the residual, m; limit: the tolerance). */
  GSP_NO_CONVERGENCE = 11
};

typedef int32_t gsp_law;
enum {
  /* The paper's law (eq. 40): per stage T = K_P e + K_D e' + Pbar - Qbar,
     U = J_d^-T T, each stage compensated with its own single-stage gravity
     (stage 2's from plate 1's measured orientation); stage 2's base motion is
     not compensated. Gains in N/m (N m/rad on the angles) and N s/m. */
  GSP_LAW_PAPER_PD = 0,
  /* Computed torque on the coupled model: U = J_d^-T (Mbar a + Cbar p' + Pbar
     - Qbar), a = p_d'' + K_D e' + K_P e, stage 2's desired relative motion
     from its world goal and plate 1's measured motion and commanded
     acceleration. Gains in 1/s^2 and 1/s. */
  GSP_LAW_COMPUTED_TORQUE = 1
};

typedef int32_t gsp_mounting;
enum {
  /* The lab's dual stage: stage 1 (E1500) on the floor, stage 2 (M600) on
     its plate; plate 1 follows the reference. */
  GSP_MOUNTING_LAB = 0,
  /* Stage 2 alone on a ship's deck: plate 1 is the ship's frame at its motion
     reference unit (the unit measures it), stage 2's base is upper_param's
     mount in that frame (the lever arm and the base's turn). Stage 1 does
     not exist: its parameters and legs 1-6 are not read, its damping,
     gains and limits and plate 1's reference are not used (zero them: they
     are still checked to be finite and valid), and its six forces are
     zero. In float, world positions round at 6e-8 of their size: with the
     base 40 m from the unit's reference point the float pose step's forces
     differ from double's by up to 1.1 % (3e-5 in the lab; README.md,
     Firmware); a reference point near the base serves float better. */
  GSP_MOUNTING_DECK = 1
};

#define GSP_PARAM_SIZE 256 /* entries of a stage's parameter array */
#define GSP_LEG_FORCES 12  /* lower stage's six, then the upper stage's six */

/* The state's ready mark, written by gsp_controller_init. */
#define GSP_STATE_READY 0x67737031u

/* Entries of the state's scratch: the step's workspace (the coupled model,
   the plates' frames and the law's intermediates) lives there rather than
   on the caller's stack. Its size is checked at compile time against what
   the core needs (6.5 kB in double, 3.3 kB in float, with an x86-64 host's
   64-byte alignment). */
#define GSP_SCRATCH_SIZE 896
/* The same for the encoder-input step's estimator (its tuning and state). */
#define GSP_ENCODER_SCRATCH_SIZE 208

/* ---- double precision ---------------------------------------------------- */

/* One stage's limits, checked every step as the host controller checks them
   (gsp::controllerStep); a zero leaves that limit unchecked, so a
   zero-initialised configuration checks none. */
typedef struct gsp_stage_limits {
  double leg_min, leg_max; /* m: each leg's stroke, checked when leg_max > 0 (then 0 <= leg_min < leg_max) */
  double force_limit;      /* N: the largest |leg force| commanded, checked when > 0 */
  double max_condition;    /* cond_2(J_d) at the measured pose at most, checked when > 0 (then >= 1) */
} gsp_stage_limits;

/* What the last step refused, readable through the state. */
typedef struct gsp_fault {
  gsp_status status; /* the last step's status: GSP_OK after a good step */
  int32_t stage;     /* 1 (lower), 2 (upper), 0 when not a stage's */
  int32_t leg;       /* 1..6 when a leg's, else 0 */
  double value;      /* the offending number: a length (m), a condition number, a force (N) */
  double limit;      /* the limit it broke */
} gsp_fault;

typedef struct gsp_controller_config {
  double lower_param[GSP_PARAM_SIZE]; /* stage 1 (E1500) on the world */
  double upper_param[GSP_PARAM_SIZE]; /* stage 2 (M600), including its mount on plate 1 */
  double gravity[3];                  /* world gravity, m/s^2, e.g. (0, 0, -9.81) */
  double lower_leg_damping;           /* viscous damping per leg the laws compensate, N s/m (0: none) */
  double upper_leg_damping;
  gsp_law law;     /* GSP_LAW_PAPER_PD or GSP_LAW_COMPUTED_TORQUE */
  double kp1, kd1; /* stage 1's gains (units: see the law) */
  double kp2, kd2; /* stage 2's gains */
  gsp_stage_limits lower_limits, upper_limits;
  gsp_mounting mounting; /* GSP_MOUNTING_LAB (0, so a zeroed configuration is the lab's) or GSP_MOUNTING_DECK */
  /* kg per leg, finite and >= 0: each leg's drive (motor rotor and ball
     screw) as a mass on its length, J (2 pi / lead)^2, which computed
     torque's model carries (docs/model.md section 5, "Leg drives"; the
     [actuator] table's reflected mass, printed by gsp robot check). All
     zero (as a zeroed configuration has them): ideal legs, the forces the
     same bits as without. Stage 1's are not read on the deck. */
  double lower_reflected_mass[6];
  double upper_reflected_mass[6];
} gsp_controller_config;

typedef struct gsp_measurement {
  double p1[6], p1_rate[6]; /* plate 1's world pose and pose rate (on the deck: the ship's, as its unit gives them) */
  double p2[6], p2_rate[6]; /* plate 2's world pose and pose rate */
  double p1_accel[6];       /* on the deck only: plate 1's acceleration, which computed torque feeds forward */
} gsp_measurement;

typedef struct gsp_reference {
  double p1[6], p1_rate[6], p1_accel[6]; /* plate 1's commanded world motion */
  double p2_goal[6];                     /* plate 2's world goal pose (held still) */
} gsp_reference;

/* Caller-owned; prepare it with gsp_controller_init. */
typedef struct gsp_controller_state {
  double safe_output[GSP_LEG_FORCES]; /* the last good leg forces, N */
  uint32_t ready;                     /* GSP_STATE_READY once prepared */
  gsp_mounting mounting;              /* the mounting init prepared it for: a step on another is refused */
  gsp_fault fault;                    /* what the last step refused */
  double scratch[GSP_SCRATCH_SIZE];   /* the step's workspace: nothing in it outlives a call */
} gsp_controller_state;

/* Checks the configuration and prepares `state`: its safe output becomes the
   leg forces that hold the poses of `hold` still on the coupled model (the
   rates in `hold` are ignored). On anything but GSP_OK the state is left
   unprepared and every step refuses it. */
gsp_status gsp_controller_init(const gsp_controller_config* config, const gsp_measurement* hold,
                               gsp_controller_state* state);

/* One controller step: writes leg_forces[GSP_LEG_FORCES] (N) and updates the
   safe output when the step succeeds. */
gsp_status gsp_controller_step(const gsp_controller_config* config, gsp_controller_state* state,
                               const gsp_measurement* measurement, const gsp_reference* reference,
                               double leg_forces[GSP_LEG_FORCES]);

/* ---- encoder input (double) ---------------------------------------------- */

/* A hexapod's controller measures its legs, not its plates. The encoder-
   input step takes the twelve leg lengths and computes both plates' poses by
   forward kinematics (Newton, warm-started from the estimate one tick on, at
   most kinematics_iterations steps per stage), then estimates their rates
   with a Kalman filter per plate coordinate on a constant-acceleration model
   (docs/model.md section 7), whose estimate, predicted over the lengths'
   latency, the law runs on. Plate coordinates: plate 1's pose in the world,
   plate 2's relative to stage 2's base (its mount on plate 1). On the deck
   plate 1 has no legs: its coordinates come from the ship's motion
   reference unit (pose and rate each tick), filtered by the same estimator
   with the unit's noise and latency and a slow corner. In float, forward
   kinematics resolves the plates to a few um (the lengths round at
   2.4e-7 m), which the estimator's rates carry into the forces: up to 4 %
   of them against double, in the lab and on the deck (README.md,
   Firmware). */
typedef struct gsp_encoder_config {
  double period;                 /* s between steps: the control tick (> 0), e.g. 1e-3 */
  double latency;                /* s: how old the lengths are when the step runs (>= 0); the estimate is
                                    predicted over it */
  double encoder_noise[2];       /* m rms of stage 1's and stage 2's encoders, their count included (> 0),
                                    e.g. 5e-8; sets each coordinate's measurement variance at the init pose */
  double corner_hz;              /* the estimator's corner (Hz, > 0): 100 for the paper's law */
  double kinematics_tolerance;   /* m: the largest leg-length residual forward kinematics accepts (> 0),
                                    e.g. 1e-10 in double, 1e-5 in float (whose lengths round at 2.4e-7 m) */
  int32_t kinematics_iterations; /* Newton steps per stage and step, at most (1 to 30); at least one is taken
                                    from the prediction, and a warm start at 1 kHz needs no more */
  /* On the deck only (GSP_MOUNTING_DECK), the motion reference unit's: */
  double deck_latency;       /* s: how old its pose and rate are when the step runs (>= 0) */
  double deck_corner_hz;     /* the estimator's corner for plate 1's coordinates (Hz, > 0), e.g. 0.5, the
                                host's default: a slower corner passes less of the unit's noise through the
                                lever arm but lags the deck more (README.md, Firmware) */
  double deck_noise[6];      /* rms error of its pose (m, m, m, rad, rad, rad; > 0) */
  double deck_rate_noise[6]; /* rms error of its pose rates (m/s, rad/s; a gyro's bias counted in), >= 0;
                                0: that rate is not given, and only the pose is filtered */
} gsp_encoder_config;

/* What the machine measures each tick for the encoder-input step. */
typedef struct gsp_encoder_measurement {
  double legs[GSP_LEG_FORCES]; /* m: legs 1-6 of stage 1 (not read on the deck), then of stage 2 */
  /* On the deck only: the ship's motion reference unit at plate 1, world
     pose and pose rate (as gsp_measurement's p1, p1_rate), and its
     acceleration, which only gsp_controller_init_legs reads (it starts the
     estimate's; each step feeds the estimate's own forward, as the host's
     simulation does). */
  double deck[6], deck_rate[6], deck_accel[6];
} gsp_encoder_measurement;

/* Caller-owned; prepare it with gsp_controller_init_legs. */
typedef struct gsp_encoder_state {
  gsp_controller_state controller;          /* safe output, fault and workspace, as for the pose step */
  double estimate[12][3];                   /* per plate coordinate: p, p', p'' at the last lengths' time */
  double covariance[12][6];                 /* their covariance, upper triangle (00 01 02 11 12 22) */
  double variance[12];                      /* each coordinate's measurement variance (m^2, rad^2) */
  double scratch[GSP_ENCODER_SCRATCH_SIZE]; /* the estimator's workspace: nothing in it outlives a call */
} gsp_encoder_state;

/* Checks both configurations and prepares `state` on the lengths `hold`:
   forward kinematics from `guess` (world poses near the machine's, e.g. its
   home poses; rates ignored) with up to 30 Newton steps, the estimator
   started at rest there, and the safe output the forces that hold those
   poses still. On the deck plate 1 is `hold`'s deck (guess.p1 is not read),
   its estimate starts at the unit's rate and acceleration, and the safe
   output holds plate 2 on a still deck. */
gsp_status gsp_controller_init_legs(const gsp_controller_config* config, const gsp_encoder_config* encoders,
                                    const gsp_encoder_measurement* hold, const gsp_measurement* guess,
                                    gsp_encoder_state* state);

/* One controller step from the measured lengths: writes leg_forces
   (N). Besides the pose step's statuses: GSP_BAD_MEASUREMENT for a NaN or
   infinite length (the fault names the stage and leg) or, on the deck, deck
   pose or rate (stage 1, leg 0), GSP_LEG_TOO_SHORT /
   GSP_LEG_TOO_LONG for a measured length outside its stroke (value: the
   length), GSP_NO_CONVERGENCE, GSP_SINGULAR. When the lengths cannot be
   solved the estimator only predicts, and the safe output is held. */
gsp_status gsp_controller_step_legs(const gsp_controller_config* config, const gsp_encoder_config* encoders,
                                    gsp_encoder_state* state, const gsp_encoder_measurement* measurement,
                                    const gsp_reference* reference, double leg_forces[GSP_LEG_FORCES]);

/* ---- single precision: the same, in float -------------------------------- */

typedef struct gsp_stage_limits_f {
  float leg_min, leg_max;
  float force_limit;
  float max_condition;
} gsp_stage_limits_f;

typedef struct gsp_fault_f {
  gsp_status status;
  int32_t stage;
  int32_t leg;
  float value;
  float limit;
} gsp_fault_f;

typedef struct gsp_controller_config_f {
  float lower_param[GSP_PARAM_SIZE];
  float upper_param[GSP_PARAM_SIZE];
  float gravity[3];
  float lower_leg_damping;
  float upper_leg_damping;
  gsp_law law;
  float kp1, kd1;
  float kp2, kd2;
  gsp_stage_limits_f lower_limits, upper_limits;
  gsp_mounting mounting;
  float lower_reflected_mass[6];
  float upper_reflected_mass[6];
} gsp_controller_config_f;

typedef struct gsp_measurement_f {
  float p1[6], p1_rate[6];
  float p2[6], p2_rate[6];
  float p1_accel[6];
} gsp_measurement_f;

typedef struct gsp_reference_f {
  float p1[6], p1_rate[6], p1_accel[6];
  float p2_goal[6];
} gsp_reference_f;

typedef struct gsp_controller_state_f {
  float safe_output[GSP_LEG_FORCES];
  uint32_t ready;
  gsp_mounting mounting;
  gsp_fault_f fault;
  float scratch[GSP_SCRATCH_SIZE];
} gsp_controller_state_f;

gsp_status gsp_controller_init_f(const gsp_controller_config_f* config, const gsp_measurement_f* hold,
                                 gsp_controller_state_f* state);

gsp_status gsp_controller_step_f(const gsp_controller_config_f* config, gsp_controller_state_f* state,
                                 const gsp_measurement_f* measurement, const gsp_reference_f* reference,
                                 float leg_forces[GSP_LEG_FORCES]);

typedef struct gsp_encoder_config_f {
  float period;
  float latency;
  float encoder_noise[2];
  float corner_hz;
  float kinematics_tolerance;
  int32_t kinematics_iterations;
  float deck_latency;
  float deck_corner_hz;
  float deck_noise[6];
  float deck_rate_noise[6];
} gsp_encoder_config_f;

typedef struct gsp_encoder_measurement_f {
  float legs[GSP_LEG_FORCES];
  float deck[6], deck_rate[6], deck_accel[6];
} gsp_encoder_measurement_f;

typedef struct gsp_encoder_state_f {
  gsp_controller_state_f controller;
  float estimate[12][3];
  float covariance[12][6];
  float variance[12];
  float scratch[GSP_ENCODER_SCRATCH_SIZE];
} gsp_encoder_state_f;

gsp_status gsp_controller_init_legs_f(const gsp_controller_config_f* config, const gsp_encoder_config_f* encoders,
                                      const gsp_encoder_measurement_f* hold, const gsp_measurement_f* guess,
                                      gsp_encoder_state_f* state);

gsp_status gsp_controller_step_legs_f(const gsp_controller_config_f* config, const gsp_encoder_config_f* encoders,
                                      gsp_encoder_state_f* state, const gsp_encoder_measurement_f* measurement,
                                      const gsp_reference_f* reference, float leg_forces[GSP_LEG_FORCES]);

/* A short name for a status ("ok", "bad_measurement", ...), for logs. */
const char* gsp_status_name(gsp_status status);

#ifdef __cplusplus
}
#endif

#endif /* GSP_CONTROLLER_H */
