// MuJoCo timing baseline for gaitlab's five-link planar biped (biped.xml).
//
// Measures, per call, in microseconds (CLOCK_MONOTONIC):
//   (a) mj_step with the RK4 integrator at a 1 ms timestep (4 model evaluations
//       per step), with a PD torque computed here in C before every step;
//   (b) mj_forward alone (one evaluation of kinematics + mass matrix + bias
//       forces + forward dynamics), on a state that changes every call.
// Each measure: a warm-up batch, then NBATCH batches of NSTEP calls, the state
// reset at the start of each batch; a batch's per-call time is its wall time /
// NSTEP, and the median/min/max are taken over the batches.
//
// Initial pose. gaitlab's relative angles q = (-10, 15, -25, -10, 15) deg are
// turned into its absolute link angles theta (src/sim/coords.rs, theta_from_q:
// t1 = q0, t2 = t1 - q1, t3 = t2 - q2, t4 = q3 - t3, t5 = t4 - q4), where a link
// with angle t points along (sin t, cos t) if it points up (stance shank, stance
// thigh, torso) and (sin t, -cos t) if it points down (swing thigh and shank).
// A MuJoCo hinge about +y by a turns +z toward +x, so an "up" body whose
// cumulative rotation is phi points along (sin phi, cos phi) and a "down" body
// along (-sin phi, -cos phi). Hence phi1 = t1, phi2 = t2, phi3 = t3, phi4 = -t4,
// phi5 = -t5, and the MuJoCo joint angles are the differences along the tree:
//   ankle = t1, stance_knee = t2 - t1, stance_hip = t3 - t2,
//   swing_hip = -t4 - t2 (its parent is the stance thigh), swing_knee = t4 - t5.
// The program checks this against the hip height of the project's model,
// 0.37 cos t1 + 0.52 cos t2.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <mujoco/mujoco.h>

#define NBATCH 11
#define NSTEP 20000
#define NV 5

static const double KP[NV] = {2000, 1000, 1000, 500, 200};
static const double KD[NV] = {300, 100, 100, 40, 10};
static double q_ref[NV];

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static void reset_state(const mjModel* m, mjData* d) {
  mj_resetData(m, d);
  memcpy(d->qpos, q_ref, sizeof q_ref);
  mju_zero(d->qvel, m->nv);
}

// PD toward the initial pose, from the current qpos/qvel: new ctrl every call.
static void pd(const mjModel* m, mjData* d) {
  for (int i = 0; i < m->nu; i++)
    d->ctrl[i] = KP[i] * (q_ref[i] - d->qpos[i]) - KD[i] * d->qvel[i];
}

static void report(const char* name, double* per_call_us) {
  qsort(per_call_us, NBATCH, sizeof(double), cmp_double);
  printf("%s median=%.3f min=%.3f max=%.3f (batches=%d x %d calls)\n", name,
         per_call_us[NBATCH / 2], per_call_us[0], per_call_us[NBATCH - 1],
         NBATCH, NSTEP);
}

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "biped.xml";
  char err[1000] = "";
  mjModel* m = mj_loadXML(path, NULL, err, sizeof err);
  if (!m) {
    fprintf(stderr, "load %s: %s\n", path, err);
    return 1;
  }
  if (m->nq != NV || m->nv != NV || m->nu != NV) {
    fprintf(stderr, "expected 5 dof / 5 actuators, got nq=%d nv=%d nu=%d\n",
            m->nq, m->nv, m->nu);
    return 1;
  }
  mjData* d = mj_makeData(m);

  const double deg = M_PI / 180.0;
  double q[NV] = {-10 * deg, 15 * deg, -25 * deg, -10 * deg, 15 * deg};
  double t1 = q[0], t2 = t1 - q[1], t3 = t2 - q[2], t4 = q[3] - t3, t5 = t4 - q[4];
  q_ref[0] = t1;
  q_ref[1] = t2 - t1;
  q_ref[2] = t3 - t2;
  q_ref[3] = -t4 - t2;
  q_ref[4] = t4 - t5;

  printf("mujoco %s, integrator=%s, timestep=%g s\n", mj_versionString(),
         m->opt.integrator == mjINT_RK4 ? "RK4" : "other", m->opt.timestep);
  printf("total mass = %.4f kg (expected 63.11)\n", mj_getTotalmass(m));

  reset_state(m, d);
  mj_forward(m, d);
  int torso = mj_name2id(m, mjOBJ_BODY, "torso");
  int swing_shank = mj_name2id(m, mjOBJ_BODY, "swing_shank");
  printf("hip height = %.6f m (expected 0.37 cos t1 + 0.52 cos t2 = %.6f)\n",
         d->xpos[3 * torso + 2], 0.37 * cos(t1) + 0.52 * cos(t2));
  // Swing foot = tip of the swing shank, 0.37 m below its body origin.
  double tip_local[3] = {0, 0, -0.37}, tip[3];
  mju_mulMatVec3(tip, d->xmat + 9 * swing_shank, tip_local);
  mju_addTo3(tip, d->xpos + 3 * swing_shank);
  printf("swing foot at x=%.6f z=%.6f m\n", tip[0], tip[2]);

  double us[NBATCH];

  // (a) mj_step, RK4.
  for (int b = -1; b < NBATCH; b++) {  // b = -1: warm-up
    reset_state(m, d);
    double t0 = now_s();
    for (int i = 0; i < NSTEP; i++) {
      pd(m, d);
      mj_step(m, d);
    }
    double t = now_s() - t0;
    if (b >= 0) us[b] = 1e6 * t / NSTEP;
  }
  printf("after %d steps (%.1f s): qpos =", NSTEP, d->time);
  for (int i = 0; i < NV; i++) printf(" %.5f", d->qpos[i]);
  printf("  (ref");
  for (int i = 0; i < NV; i++) printf(" %.5f", q_ref[i]);
  printf(")\n");
  for (int w = 0; w < mjNWARNING; w++)
    if (d->warning[w].number) printf("warning %d raised %d times\n", w, d->warning[w].number);
  report("mj_step_rk4_us", us);

  // (b) mj_forward alone. To keep the state moving, each call is followed by
  // a hand-written semi-implicit Euler update of the 5 hinge angles (a few
  // flops, negligible next to mj_forward).
  const double h = m->opt.timestep;
  for (int b = -1; b < NBATCH; b++) {
    reset_state(m, d);
    double t0 = now_s();
    for (int i = 0; i < NSTEP; i++) {
      pd(m, d);
      mj_forward(m, d);
      for (int k = 0; k < NV; k++) {
        d->qvel[k] += h * d->qacc[k];
        d->qpos[k] += h * d->qvel[k];
      }
    }
    double t = now_s() - t0;
    if (b >= 0) us[b] = 1e6 * t / NSTEP;
  }
  report("mj_forward_us", us);

  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
