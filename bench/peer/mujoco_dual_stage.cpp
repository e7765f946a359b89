#include "mujoco_dual_stage.h"

#include "mjcf_dual_stage.h"

#include "gsp/kinematics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace gsp::peer {
namespace {

// mj_loadXML reads files; the text goes through MuJoCo's in-memory file system.
mjModel* compile(const std::string& mjcf) {
  const char* name = "gsp_dual_stage.xml";
  auto vfs = std::make_unique<mjVFS>();  // 2 MB of file-name slots: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the in-memory MJCF file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo refused the dual stage's MJCF: ") + error);
  return m;
}

}  // namespace

MujocoDualStage::MujocoDualStage(const DualStageModel& gsp_model, const std::string& mjcf)
    : gsp_(gsp_model), m_(compile(mjcf)), d_(mj_makeData(m_)), scratch_(mj_makeData(m_)) {
  for (int s = 0; s < 2; ++s) {
    plates_[s] = joint(plateName(s + 1));
    for (int i = 0; i < kLegs; ++i) {
      const char* coordinates[] = {"d", "theta", "psi"};  // gsp's X order
      for (int c = 0; c < 3; ++c)
        legs_[s][i][c] = joint(legJointName(s + 1, i + 1, coordinates[c]));
    }
  }
}

MujocoDualStage::~MujocoDualStage() {
  mj_deleteData(scratch_);
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

MujocoDualStage::Joint MujocoDualStage::joint(const std::string& name) const {
  const int id = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo model: no joint " + name);
  return {m_->jnt_qposadr[id], m_->jnt_dofadr[id]};
}

Status MujocoDualStage::setState(const Vector12d& p, const Vector12d& pd, const Vector12d& U) {
  const Vector6d p1 = p.head<6>(), p2 = p.tail<6>(), pd1 = pd.head<6>(), pd2 = pd.tail<6>();
  const FrameMotion plate1 = frameMotion(poseWithRate(p1, pd1));
  const FrameMotion plate2 = composeMotion(mountedMotion(plate1, gsp_.mount), frameMotion(poseWithRate(p2, pd2)));
  const FrameMotion* plates[] = {&plate1, &plate2};
  for (int s = 0; s < 2; ++s) {
    const FrameMotion& f = *plates[s];
    const Eigen::Quaterniond q(f.T.R);
    mjtNum* qpos = d_->qpos + plates_[s].qpos;
    mjtNum* qvel = d_->qvel + plates_[s].dof;
    Eigen::Map<Eigen::Vector3d>{qpos} = f.T.t;
    qpos[3] = q.w(), qpos[4] = q.x(), qpos[5] = q.y(), qpos[6] = q.z();
    Eigen::Map<Eigen::Vector3d>{qvel} = f.v;
    Eigen::Map<Eigen::Vector3d>{qvel + 3} = f.T.R.transpose() * f.w;  // body axes
  }

  const StageModel* stages[] = {&gsp_.lower, &gsp_.upper};
  const Vector6d* poses[] = {&p1, &p2};
  const Vector6d* rates[] = {&pd1, &pd2};
  mju_zero(d_->qfrc_applied, m_->nv);
  for (int s = 0; s < 2; ++s) {
    StageKinematics k;
    if (const Status st = inverseKinematics(*stages[s], *poses[s], *rates[s], k); !st.ok()) return st.atStage(s + 1);
    for (int i = 0; i < kLegs; ++i)
      for (int c = 0; c < 3; ++c) {
        d_->qpos[legs_[s][i][c].qpos] = k.q[6 * c + i];
        d_->qvel[legs_[s][i][c].dof] = k.qd[6 * c + i];
      }
    for (int i = 0; i < kLegs; ++i)
      d_->qfrc_applied[legs_[s][i][0].dof] = U[6 * s + i];  // along the slide: the leg's force
  }
  return Status::success();
}

FrameMotion MujocoDualStage::plateMotion(int stage, bool with_accelerations) const {
  const mjtNum* qpos = d_->qpos + plates_[stage].qpos;
  const mjtNum* qvel = d_->qvel + plates_[stage].dof;
  const mjtNum* qacc = d_->qacc + plates_[stage].dof;
  FrameMotion f;
  f.T.R = Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]).normalized().toRotationMatrix();
  f.T.t = Eigen::Map<const Eigen::Vector3d>(qpos);
  f.v = Eigen::Map<const Eigen::Vector3d>(qvel);
  f.w = f.T.R * Eigen::Map<const Eigen::Vector3d>(qvel + 3);
  if (with_accelerations) {
    // The body-axes angular velocity's rate is the world one's in body axes.
    f.v_dot = Eigen::Map<const Eigen::Vector3d>(qacc);
    f.w_dot = f.T.R * Eigen::Map<const Eigen::Vector3d>(qacc + 3);
  }
  return f;
}

void MujocoDualStage::plateState(Vector12d& p, Vector12d& pd) const {
  const FrameMotion plate1 = plateMotion(0, false);
  const PoseMotion m1 = poseMotion(plate1);
  const PoseMotion m2 = poseMotion(relativeMotion(mountedMotion(plate1, gsp_.mount), plateMotion(1, false)));
  p << m1.p, m2.p;
  pd << m1.pd, m2.pd;
}

Vector12d MujocoDualStage::plateAccelerations() const {
  const FrameMotion plate1 = plateMotion(0, true);
  const PoseMotion m1 = poseMotion(plate1);
  const PoseMotion m2 = poseMotion(relativeMotion(mountedMotion(plate1, gsp_.mount), plateMotion(1, true)));
  Vector12d pdd;
  pdd << m1.pdd, m2.pdd;
  return pdd;
}

void MujocoDualStage::forwardWithVelocityProduct() {
  const double h = 1e-6;
  const int nq = m_->nq, nv = m_->nv;
  mj_forward(m_, d_);
  const int n = d_->nefc;
  std::vector<double> jd(n, 0.0);
  for (const double sign : {1.0, -1.0}) {
    mju_copy(scratch_->qpos, d_->qpos, nq);
    mju_copy(scratch_->qvel, d_->qvel, nv);
    mj_integratePos(m_, scratch_->qpos, d_->qvel, sign * h);
    mj_fwdPosition(m_, scratch_);
    mj_fwdVelocity(m_, scratch_);
    for (int i = 0; i < n; ++i)
      jd[i] += sign * scratch_->efc_vel[i] / (2 * h);
  }
  for (int i = 0; i < n; ++i)
    d_->efc_aref[i] -= jd[i];
  mj_forwardSkip(m_, d_, mjSTAGE_VEL, 1);
}

double MujocoDualStage::closureResidual() const {
  double r = 0;
  for (int i = 0; i < d_->nefc; ++i)
    if (d_->efc_type[i] == mjCNSTR_EQUALITY) r = std::max(r, std::abs(d_->efc_pos[i]));
  return r;
}

double MujocoDualStage::closureRateResidual() const {
  double r = 0;
  for (int i = 0; i < d_->nefc; ++i)
    if (d_->efc_type[i] == mjCNSTR_EQUALITY) r = std::max(r, std::abs(d_->efc_vel[i]));
  return r;
}

}  // namespace gsp::peer
