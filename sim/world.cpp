#include "sim/world.h"

#include <ode/ode.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>

#include "core/fingerprint.h"
#include "sim/contact_surfaces.h"
#include "sim/goal_boxes.h"
#include "sim/self_collision.h"

namespace sim {
namespace {

constexpr int kMaxContactsPerPair = 16;  // storage; PhysicsSpec limits the count actually used

std::string OdeText(const char* kind, int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  return std::string("ODE ") + kind + " " + std::to_string(num) + ": " + text;
}

// ODE's default error and debug handlers abort the process; an ODE fault (a degenerate pose or
// speed that got past the input checks) becomes an exception the command reports instead
[[noreturn]] void OdeError(int num, const char* msg, va_list ap) {
  throw std::runtime_error(OdeText("error", num, msg, ap) + " (numerical fault in the simulation)");
}
[[noreturn]] void OdeDebug(int num, const char* msg, va_list ap) {
  throw std::runtime_error(OdeText("internal error", num, msg, ap) + " (numerical fault in the simulation)");
}
// a warning: on stderr, never on stdout where the JSON goes
void OdeMessage(int num, const char* msg, va_list ap) {
  std::fprintf(stderr, "kicklab: %s\n", OdeText("message", num, msg, ap).c_str());
}

void InitOdeOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(OdeError);
    dSetDebugHandler(OdeDebug);
    dSetMessageHandler(OdeMessage);
    dInitODE2(0);
  });
}

// what a geom is, for the collision callback
struct GeomInfo {
  SurfaceKind kind = SurfaceKind::kStatic;
  int robot = -1;  // -1: not part of a robot
  int body = -1;   // body index in the model
};

struct FeedbackRecord {
  int robot;
  int body;
  bool body_is_first;  // the robot body is the joint's first body
  dJointFeedback* feedback;
};

Eigen::Vector3d ToEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

void FnvDouble(std::uint64_t* h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>(bits >> (8 * i));  // little-endian on every host
  *h = core::Fnv1a64(std::string_view(bytes, sizeof bytes), *h);
}

// one body's state, read and written exactly (the quaternion's bits survive ODE's renormalisation)
BodyState ReadBody(dBodyID id) {
  BodyState b;
  b.p_W = ToEigen(dBodyGetPosition(id));
  const dReal* q = dBodyGetQuaternion(id);
  b.q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  b.v_W = ToEigen(dBodyGetLinearVel(id));
  b.w_W = ToEigen(dBodyGetAngularVel(id));
  b.enabled = dBodyIsEnabled(id) != 0;
  return b;
}

void WriteBody(dBodyID id, const BodyState& b) {
  dBodySetPosition(id, b.p_W.x(), b.p_W.y(), b.p_W.z());
  const dQuaternion q = {b.q_WB.w(), b.q_WB.x(), b.q_WB.y(), b.q_WB.z()};
  dBodySetQuaternion(id, q);
  dReal* q_body = const_cast<dReal*>(dBodyGetQuaternion(id));
  for (int i = 0; i < 4; ++i) q_body[i] = q[i];
  dQtoR(q_body, const_cast<dReal*>(dBodyGetRotation(id)));
  dBodySetLinearVel(id, b.v_W.x(), b.v_W.y(), b.v_W.z());
  dBodySetAngularVel(id, b.w_W.x(), b.w_W.y(), b.w_W.z());
  dBodySetForce(id, 0, 0, 0);
  dBodySetTorque(id, 0, 0, 0);
  // enabling resets ODE's idle counters, so a written body always starts them afresh
  dBodyEnable(id);
  if (!b.enabled) dBodyDisable(id);
}

}  // namespace

struct World::Ode {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dBodyID ball = nullptr;
  std::vector<dSpaceID> robot_spaces;
  std::vector<std::vector<dBodyID>> bodies;   // [robot][body]
  std::vector<std::vector<dJointID>> joints;  // [robot][joint]
  std::vector<std::vector<double>> motor_vel; // [robot][joint]
  std::vector<char> robot_enabled;
  std::vector<Eigen::Vector3d> torso_prev_v;
  std::deque<GeomInfo> geom_info;  // stable addresses for dGeomSetData
  std::vector<dJointFeedback> feedback_pool;
  std::vector<FeedbackRecord> feedback_used;
  std::vector<char> ball_touched;  // [robot], last step
  std::unique_ptr<SelfCollisionRule> self_collision;
  std::vector<std::vector<std::int64_t>> freeze_cycle;  // [robot][joint], SelfCollisionRule
  std::int64_t self_collision_freezes = 0;
  int contact_count = 0;
  int max_contacts = 4;
  const World* owner = nullptr;

  GeomInfo* Info(SurfaceKind kind, int robot, int body) {
    geom_info.push_back(GeomInfo{kind, robot, body});
    return &geom_info.back();
  }
  static void NearCallback(void* data, dGeomID o1, dGeomID o2);
};

void World::Ode::NearCallback(void* data, dGeomID o1, dGeomID o2) {
  auto* self = static_cast<World::Ode*>(data);
  if (dGeomIsSpace(o1) || dGeomIsSpace(o2)) {
    // a robot's own space is never collided with itself: no self-collision (disableInnerCollision)
    dSpaceCollide2(o1, o2, data, &NearCallback);
    return;
  }
  dBodyID b1 = dGeomGetBody(o1);
  dBodyID b2 = dGeomGetBody(o2);
  if (!b1 && !b2) return;
  // Contacts of asleep bodies are made too, as SimSpark makes them (spec §4 skips only pairs that
  // share a non-contact joint): when a contact wakes a body in this step, ODE's island builder
  // pulls in its other contacts. Skipping them lost the resting ball's ground contact in the step
  // the toe meets it (issue 12: the launch was 4-7 deg steeper than the server's).
  const auto* g1 = static_cast<const GeomInfo*>(dGeomGetData(o1));
  const auto* g2 = static_cast<const GeomInfo*>(dGeomGetData(o2));
  if (g1->robot >= 0 && g1->robot == g2->robot) return;

  dContact contact[kMaxContactsPerPair];
  const int n = dCollide(o1, o2, self->max_contacts, &contact[0].geom, sizeof(dContact));
  if (n <= 0) return;
  if (g1->kind == SurfaceKind::kBall && g2->robot >= 0) self->ball_touched[g2->robot] = 1;
  if (g2->kind == SurfaceKind::kBall && g1->robot >= 0) self->ball_touched[g1->robot] = 1;

  const Surface s = PairSurface(g1->kind, g2->kind);
  int mode = 0;
  if (s.slip_on) mode |= dContactSlip1 | dContactSlip2;
  if (s.soft_erp_on) mode |= dContactSoftERP;
  if (s.soft_cfm_on) mode |= dContactSoftCFM;
  if (s.bounce_on) mode |= dContactBounce;
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& sp = contact[i].surface;
    sp.mode = mode;
    sp.mu = dInfinity;  // never set in SimSpark: friction limited only by force-dependent slip
    sp.slip1 = sp.slip2 = s.slip;
    sp.soft_erp = s.soft_erp;
    sp.soft_cfm = s.soft_cfm;
    sp.bounce = s.bounce;
    sp.bounce_vel = s.bounce_vel;
    dJointID j = dJointCreateContact(self->world, self->contacts, &contact[i]);
    dJointAttach(j, b1, b2);
    ++self->contact_count;
    // force sensing for robot bodies touching anything (foot pressure perceptors read feet and toes)
    for (int side = 0; side < 2; ++side) {
      const GeomInfo* g = side == 0 ? g1 : g2;
      if (g->robot < 0 || self->feedback_used.size() >= self->feedback_pool.size()) continue;
      dJointFeedback* fb = &self->feedback_pool[self->feedback_used.size()];
      dJointSetFeedback(j, fb);
      self->feedback_used.push_back(FeedbackRecord{g->robot, g->body, side == 0, fb});
      break;  // one feedback per joint; a robot-robot contact senses only the first robot
    }
  }
}

World::World(std::shared_ptr<const robot_models::RobotModel> model, const FieldSpec& field,
             const BallSpec& ball, const PhysicsSpec& physics, int num_robots)
    : model_(std::move(model)), field_(field), ball_(ball), physics_(physics),
      num_robots_(num_robots), ode_(std::make_unique<Ode>()) {
  InitOdeOnce();
  Ode& o = *ode_;
  o.owner = this;
  o.max_contacts = std::min(physics_.max_contacts_per_pair, kMaxContactsPerPair);
  o.world = dWorldCreate();
  dWorldSetGravity(o.world, 0, 0, physics_.gravity_z);
  dWorldSetCFM(o.world, physics_.world_cfm);
  dWorldSetERP(o.world, physics_.world_erp);
  dWorldSetContactSurfaceLayer(o.world, physics_.surface_layer_m);
  // ODE's default thresholds (0.01 m/s, 0.01 rad/s, 10 steps, time 0) are what SimSpark runs with
  dWorldSetAutoDisableFlag(o.world, physics_.auto_disable ? 1 : 0);
  // simple spaces, not SimSpark's hash spaces: the same pairs collide, but in an order fixed by
  // creation order rather than by hashing, which keeps the contact order (and results) reproducible
  o.space = dSimpleSpaceCreate(nullptr);
  o.contacts = dJointGroupCreate(0);
  o.feedback_pool.resize(1024);

  // field (spec §2): ground plane, goals, outer walls
  dGeomSetData(dCreatePlane(o.space, 0, 0, 1, 0), o.Info(SurfaceKind::kGround, -1, -1));
  auto add_box = [&](double lx, double ly, double lz, double x, double y, double z) {
    dGeomID g = dCreateBox(o.space, lx, ly, lz);
    dGeomSetPosition(g, x, y, z);
    dGeomSetData(g, o.Info(SurfaceKind::kStatic, -1, -1));
  };
  for (const GoalBox& b : GoalBoxes(field_)) {
    dGeomID g = dCreateBox(o.space, b.size.x(), b.size.y(), b.size.z());
    if (b.tilt_y_rad != 0) {
      dMatrix3 R;
      dRFromAxisAndAngle(R, 0, 1, 0, b.tilt_y_rad);
      dGeomSetRotation(g, R);
    }
    dGeomSetPosition(g, b.centre.x(), b.centre.y(), b.centre.z());
    dGeomSetData(g, o.Info(SurfaceKind::kStatic, -1, -1));
  }
  const double hl = field_.HalfLength();
  // outer walls: 1 m thick boxes centred on z = 0, a third of the length beyond the goal lines and
  // three quarters of the width beyond the touch lines (spec §2, derived)
  const double wx = hl + field_.length_m / 3 - 0.01, wy = field_.HalfWidth() + 0.75 * field_.width_m;
  add_box(1, 2 * wy + 1, 1, wx, 0, 0);
  add_box(1, 2 * wy + 1, 1, -wx, 0, 0);
  add_box(2 * wx + 1 - 0.02, 1, 1, 0, wy, 0);
  add_box(2 * wx + 1 - 0.02, 1, 1, 0, -wy, 0);

  // ball (spec §3)
  o.ball = dBodyCreate(o.world);
  dMass m;
  dMassSetSphereTotal(&m, ball_.mass_kg, ball_.radius_m);
  dBodySetMass(o.ball, &m);
  dGeomID bg = dCreateSphere(o.space, ball_.radius_m);
  dGeomSetBody(bg, o.ball);
  dGeomSetData(bg, o.Info(SurfaceKind::kBall, -1, -1));
  dBodySetPosition(o.ball, 0, 0, ball_.radius_m);

  // robots
  const auto& bodies = model_->bodies;
  o.robot_spaces.resize(num_robots_);
  o.bodies.resize(num_robots_);
  o.joints.resize(num_robots_);
  o.motor_vel.assign(num_robots_, std::vector<double>(model_->joints.size(), 0.0));
  o.robot_enabled.assign(num_robots_, 1);
  o.torso_prev_v.assign(num_robots_, Eigen::Vector3d::Zero());
  o.ball_touched.assign(num_robots_, 0);
  o.self_collision = std::make_unique<SelfCollisionRule>(*model_, physics_.self_collision);
  o.freeze_cycle.assign(num_robots_, std::vector<std::int64_t>(model_->joints.size(),
                                                               SelfCollisionRule::kNever));
  for (int r = 0; r < num_robots_; ++r) {
    o.robot_spaces[r] = dSimpleSpaceCreate(o.space);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const auto& body = bodies[b];
      dBodyID id = dBodyCreate(o.world);
      dMass bm;
      const Eigen::Matrix3d& I = body.inertia_B;
      dMassSetParameters(&bm, body.mass_kg, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                         I(1, 2));
      dBodySetMass(id, &bm);
      for (const auto& shape : body.collisions) {
        dGeomID g = nullptr;
        switch (shape.kind) {
          case robot_models::ShapeKind::kBox:
            g = dCreateBox(o.robot_spaces[r], shape.size.x(), shape.size.y(), shape.size.z());
            break;
          case robot_models::ShapeKind::kSphere:
            g = dCreateSphere(o.robot_spaces[r], shape.size.x());
            break;
          case robot_models::ShapeKind::kCapsule:
            g = dCreateCapsule(o.robot_spaces[r], shape.size.x(), shape.size.y());
            break;
          case robot_models::ShapeKind::kCylinder:
            g = dCreateCylinder(o.robot_spaces[r], shape.size.x(), shape.size.y());
            break;
        }
        dGeomSetBody(g, id);
        const Eigen::Vector3d t = shape.X_BS.translation();
        dGeomSetOffsetPosition(g, t.x(), t.y(), t.z());
        const Eigen::Quaterniond q(shape.X_BS.rotation());
        const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
        dGeomSetOffsetQuaternion(g, dq);
        dGeomSetData(g, o.Info(SurfaceKind::kRobot, r, static_cast<int>(b)));
      }
      o.bodies[r].push_back(id);
    }
    // place at the zero pose so the hinges are created with zero angle
    PlaceRobot(r, -2.0 - 2.0 * r, -5.0, 0.0);
    for (const auto& joint : model_->joints) {
      dJointID j = dJointCreateHinge(o.world, nullptr);
      // SimSpark attaches (body1 = child, body2 = parent), so the angle is child relative to parent
      dJointAttach(j, o.bodies[r][joint.child_body], o.bodies[r][joint.parent_body]);
      const Eigen::Isometry3d X_WM = BodyPose(r, 0) * model_->bodies[0].X_MB.inverse();
      const Eigen::Vector3d a = X_WM * joint.anchor_M;
      const Eigen::Vector3d ax = X_WM.linear() * joint.axis_M;
      dJointSetHingeAnchor(j, a.x(), a.y(), a.z());
      dJointSetHingeAxis(j, ax.x(), ax.y(), ax.z());
      // hingejoint.rsg: 10 N·m motor, motor CFM 1e-8, stop CFM 1e-8, stop ERP 0.8, fudge 1e-5, bounce 1
      dJointSetHingeParam(j, dParamLoStop, joint.lower_rad);
      dJointSetHingeParam(j, dParamHiStop, joint.upper_rad);
      dJointSetHingeParam(j, dParamFMax, joint.max_torque_nm);
      dJointSetHingeParam(j, dParamCFM, 1e-8);
      dJointSetHingeParam(j, dParamStopCFM, 1e-8);
      dJointSetHingeParam(j, dParamStopERP, 0.8);
      dJointSetHingeParam(j, dParamFudgeFactor, 1e-5);
      dJointSetHingeParam(j, dParamBounce, 1.0);
      dJointSetHingeParam(j, dParamVel, 0.0);
      o.joints[r].push_back(j);
    }
  }
}

World::~World() {
  if (!ode_) return;
  dJointGroupDestroy(ode_->contacts);
  dSpaceDestroy(ode_->space);  // destroys the geoms and sub-spaces it holds (cleanup on by default)
  dWorldDestroy(ode_->world);
}

void World::PlaceBall(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  dBodySetPosition(ode_->ball, p.x(), p.y(), p.z());
  const dQuaternion q = {1, 0, 0, 0};
  dBodySetQuaternion(ode_->ball, q);
  dBodySetLinearVel(ode_->ball, v.x(), v.y(), v.z());
  dBodySetAngularVel(ode_->ball, 0, 0, 0);
  dBodySetForce(ode_->ball, 0, 0, 0);
  dBodySetTorque(ode_->ball, 0, 0, 0);
  dBodyEnable(ode_->ball);
}

Eigen::Vector3d World::BallPosition() const { return ToEigen(dBodyGetPosition(ode_->ball)); }
Eigen::Quaterniond World::BallOrientation() const {
  const dReal* q = dBodyGetQuaternion(ode_->ball);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
Eigen::Vector3d World::BallVelocity() const { return ToEigen(dBodyGetLinearVel(ode_->ball)); }
Eigen::Vector3d World::BallAngularVelocity() const {
  return ToEigen(dBodyGetAngularVel(ode_->ball));
}

BallZone World::BallZoneNow() const {
  return ClassifyBall(BallPosition(), BallVelocity(), field_, ball_, physics_.goal_rule);
}

void World::PlaceRobot(int r, double x, double y, double heading, double torso_z) {
  const Eigen::Isometry3d X_WT =
      Eigen::Translation3d(x, y, torso_z) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d X_TM = model_->bodies[0].X_MB.inverse();
  for (std::size_t b = 0; b < ode_->bodies[r].size(); ++b) {
    const Eigen::Isometry3d X_WB = X_WT * X_TM * model_->bodies[b].X_MB;
    dBodyID id = ode_->bodies[r][b];
    const Eigen::Vector3d p = X_WB.translation();
    const Eigen::Quaterniond q(X_WB.rotation());
    dBodySetPosition(id, p.x(), p.y(), p.z());
    const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
    dBodySetQuaternion(id, dq);
    dBodySetLinearVel(id, 0, 0, 0);
    dBodySetAngularVel(id, 0, 0, 0);
    dBodySetForce(id, 0, 0, 0);
    dBodySetTorque(id, 0, 0, 0);
    dBodyEnable(id);
  }
  ode_->robot_enabled[r] = 1;
  ode_->torso_prev_v[r].setZero();
  for (std::size_t j = 0; j < ode_->joints[r].size(); ++j) {
    ode_->motor_vel[r][j] = 0;
    dJointSetHingeParam(ode_->joints[r][j], dParamVel, 0.0);
  }
  // a placement comes before play: nothing stays frozen (the server unfreezes in paused modes)
  std::fill(ode_->freeze_cycle[r].begin(), ode_->freeze_cycle[r].end(), SelfCollisionRule::kNever);
}

const std::vector<BodyState>& World::InitDropShape() {
  if (!init_drop_shape_.empty()) return init_drop_shape_;
  // a world of one robot on an empty field: where init drops it does not change the shape
  World drop(model_, field_, ball_, physics_, 1);
  drop.PlaceBall({0, 6, ball_.radius_m});
  drop.PlaceRobot(0, 0, 0, 0, kInitTorsoZ);
  for (int k = 0; k < kInitDropSteps; ++k) {
    if (drop.Step() != StepStatus::kOk)
      throw std::runtime_error("init drop: the robot's drop did not step cleanly");
  }
  const std::vector<BodyState> states = drop.RobotBodyStates(0);
  const Eigen::Quaterniond q_TW = states[0].q_WB.conjugate();
  for (const BodyState& b : states) {
    BodyState rel;
    rel.p_W = q_TW * (b.p_W - states[0].p_W);
    rel.q_WB = q_TW * b.q_WB;
    init_drop_shape_.push_back(rel);
  }
  return init_drop_shape_;
}

void World::TrainerMoveRobot(int r, double x, double y, double heading, double torso_z) {
  PlaceRobot(r, x, y, heading, torso_z);
  const std::vector<BodyState>& shape = InitDropShape();
  const Eigen::Quaterniond q_WT(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d p_WT(x, y, torso_z);
  for (std::size_t b = 0; b < ode_->bodies[r].size(); ++b) {
    BodyState s;
    s.p_W = p_WT + q_WT * shape[b].p_W;
    s.q_WB = q_WT * shape[b].q_WB;
    WriteBody(ode_->bodies[r][b], s);
  }
}

void World::SetJointVelocity(int r, int j, double v) {
  const auto& joint = model_->joints[j];
  const double angle = JointAngle(r, j);
  // 0.7.2+ hinge effector: ignore new commands while the joint is at or beyond a stop
  if (angle <= joint.lower_rad || angle >= joint.upper_rad) return;
  // a joint frozen by the self-collision rule takes every command as 0
  if (ode_->self_collision->Frozen(ode_->freeze_cycle[r][j], cycle_)) v = 0.0;
  v = std::clamp(v, -joint.max_speed_rad_s, joint.max_speed_rad_s);
  ode_->motor_vel[r][j] = v;
  dJointSetHingeParam(ode_->joints[r][j], dParamVel, v);
  if (v != 0.0) dBodyEnable(ode_->bodies[r][joint.child_body]);
}

double World::JointVelocityCommand(int r, int j) const { return ode_->motor_vel[r][j]; }

std::vector<double> World::JointVelocityCommands(int r) const { return ode_->motor_vel[r]; }

double World::JointAngle(int r, int j) const { return dJointGetHingeAngle(ode_->joints[r][j]); }

std::vector<double> World::JointAngles(int r) const {
  std::vector<double> a(ode_->joints[r].size());
  for (std::size_t j = 0; j < a.size(); ++j) a[j] = dJointGetHingeAngle(ode_->joints[r][j]);
  return a;
}

Eigen::Isometry3d World::BodyPose(int r, int b) const {
  dBodyID id = ode_->bodies[r][b];
  const dReal* q = dBodyGetQuaternion(id);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  X.translation() = ToEigen(dBodyGetPosition(id));
  return X;
}

std::vector<Eigen::Isometry3d> World::BodyPoses(int r) const {
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t b = 0; b < ode_->bodies[r].size(); ++b) poses.push_back(BodyPose(r, b));
  return poses;
}

Eigen::Vector3d World::TorsoPosition(int r) const {
  return ToEigen(dBodyGetPosition(ode_->bodies[r][0]));
}

Eigen::Vector3d World::TorsoUp(int r) const { return BodyPose(r, 0).linear().col(2); }

Eigen::Vector3d World::GyroDegPerS(int r) const {
  const Eigen::Matrix3d R = BodyPose(r, 0).linear();
  return R.transpose() * ToEigen(dBodyGetAngularVel(ode_->bodies[r][0])) * (180.0 / M_PI);
}

Eigen::Vector3d World::AccelerometerMPerS2(int r) const {
  const Eigen::Matrix3d R = BodyPose(r, 0).linear();
  const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(ode_->bodies[r][0]));
  const Eigen::Vector3d a = (v - ode_->torso_prev_v[r]) / physics_.step_s -
                            Eigen::Vector3d(0, 0, physics_.gravity_z);
  return R.transpose() * a;
}

ContactForce World::FootForce(int r, int b) const {
  ContactForce f;
  for (const auto& rec : ode_->feedback_used) {
    if (rec.robot != r || rec.body != b) continue;
    f.touching = true;
    f.force_W += rec.body_is_first ? ToEigen(rec.feedback->f1) : ToEigen(rec.feedback->f2);
  }
  return f;
}

void World::SetRobotEnabled(int r, bool enabled) {
  for (dBodyID id : ode_->bodies[r]) enabled ? dBodyEnable(id) : dBodyDisable(id);
  ode_->robot_enabled[r] = enabled ? 1 : 0;
}

std::vector<BodyState> World::RobotBodyStates(int r) const {
  std::vector<BodyState> out;
  for (dBodyID id : ode_->bodies[r]) out.push_back(ReadBody(id));
  return out;
}

void World::SetRobotBodyStates(int r, const std::vector<BodyState>& states,
                               const std::vector<double>& motor_velocity) {
  for (std::size_t k = 0; k < ode_->bodies[r].size(); ++k) WriteBody(ode_->bodies[r][k], states.at(k));
  for (std::size_t j = 0; j < ode_->joints[r].size(); ++j) {
    ode_->motor_vel[r][j] = motor_velocity.at(j);
    dJointSetHingeParam(ode_->joints[r][j], dParamVel, motor_velocity[j]);
  }
  ode_->robot_enabled[r] = 1;
  ode_->torso_prev_v[r] = ToEigen(dBodyGetLinearVel(ode_->bodies[r][0]));
}

bool World::RobotEnabled(int r) const { return ode_->robot_enabled[r] != 0; }

StepStatus World::Step() {
  Ode& o = *ode_;
  // drag controllers (dragcontroller.cpp), on awake bodies only, as SimSpark skips disabled ones
  if (dBodyIsEnabled(o.ball)) {
    const Eigen::Vector3d v = BallVelocity(), w = BallAngularVelocity();
    dBodyAddForce(o.ball, -ball_.linear_drag * v.x(), -ball_.linear_drag * v.y(),
                  -ball_.linear_drag * v.z());
    dBodyAddTorque(o.ball, -ball_.angular_drag * w.x(), -ball_.angular_drag * w.y(),
                   -ball_.angular_drag * w.z());
  }
  for (int r = 0; r < num_robots_; ++r) {
    o.torso_prev_v[r] = ToEigen(dBodyGetLinearVel(o.bodies[r][0]));
    for (dBodyID id : o.bodies[r]) {
      if (!dBodyIsEnabled(id)) continue;
      const dReal* v = dBodyGetLinearVel(id);
      const dReal* w = dBodyGetAngularVel(id);
      const double kl = physics_.body_linear_drag, ka = physics_.body_angular_drag;
      dBodyAddForce(id, -kl * v[0], -kl * v[1], -kl * v[2]);
      dBodyAddTorque(id, -ka * w[0], -ka * w[1], -ka * w[2]);
    }
  }
  o.feedback_used.clear();
  std::fill(o.ball_touched.begin(), o.ball_touched.end(), 0);
  o.contact_count = 0;
  dSpaceCollide(o.space, &o, &Ode::NearCallback);
  dWorldStep(o.world, physics_.step_s);
  dJointGroupEmpty(o.contacts);
  time_s_ += physics_.step_s;
  ++cycle_;
  // robots auto-disable body by body; keep our flag true while any body is awake
  for (int r = 0; r < num_robots_; ++r) {
    bool any = false;
    for (dBodyID id : o.bodies[r]) any = any || dBodyIsEnabled(id);
    if (any) o.robot_enabled[r] = 1;
    // the referee's self-collision check, on the poses this step produced; a robot with every
    // body asleep has not moved since it was last checked
    if (any) o.self_collision_freezes += o.self_collision->Apply(BodyPoses(r), cycle_, o.freeze_cycle[r]);
  }
  const Eigen::Vector3d pb = BallPosition();
  bool finite = pb.allFinite() && pb.norm() < 1e3;
  for (int r = 0; r < num_robots_ && finite; ++r) {
    const Eigen::Vector3d pt = TorsoPosition(r);
    finite = pt.allFinite() && pt.norm() < 1e3;
  }
  return finite ? StepStatus::kOk : StepStatus::kNumericalTrouble;
}

std::int64_t World::SelfCollisionFreezes() const { return ode_->self_collision_freezes; }

bool World::JointFrozen(int r, int j) const {
  return ode_->self_collision->Frozen(ode_->freeze_cycle[r][j], cycle_);
}

bool World::BallTouchedRobot(int r) const { return ode_->ball_touched[r] != 0; }
int World::LastContactCount() const { return ode_->contact_count; }

WorldSnapshot World::Save() const {
  WorldSnapshot s;
  auto save = [&](dBodyID id) { s.bodies.push_back(ReadBody(id)); };
  save(ode_->ball);
  for (int r = 0; r < num_robots_; ++r) {
    for (dBodyID id : ode_->bodies[r]) save(id);
    s.motor_velocity.insert(s.motor_velocity.end(), ode_->motor_vel[r].begin(),
                            ode_->motor_vel[r].end());
  }
  s.robot_enabled = ode_->robot_enabled;
  for (const auto& f : ode_->freeze_cycle) s.freeze_cycle.insert(s.freeze_cycle.end(), f.begin(), f.end());
  s.time_s = time_s_;
  s.cycle = cycle_;
  return s;
}

void World::Restore(const WorldSnapshot& s) {
  // ODE moves a geom to the front of its space's list only when it turns from clean to dirty,
  // and an episode ends with dirty geoms; cleaning first makes the writes below set one list
  // order, so the order contacts are generated in (and the solver's rounding) does not depend on
  // the episodes this process ran before
  dSpaceClean(ode_->space);
  for (dSpaceID space : ode_->robot_spaces) dSpaceClean(space);
  std::size_t k = 0;
  auto restore = [&](dBodyID id) { WriteBody(id, s.bodies.at(k++)); };
  restore(ode_->ball);
  std::size_t m = 0;
  for (int r = 0; r < num_robots_; ++r) {
    for (dBodyID id : ode_->bodies[r]) restore(id);
    for (std::size_t j = 0; j < ode_->joints[r].size(); ++j) {
      ode_->motor_vel[r][j] = s.motor_velocity.at(m++);
      dJointSetHingeParam(ode_->joints[r][j], dParamVel, ode_->motor_vel[r][j]);
    }
    ode_->torso_prev_v[r] = ToEigen(dBodyGetLinearVel(ode_->bodies[r][0]));
  }
  ode_->robot_enabled = s.robot_enabled;
  std::size_t f = 0;
  for (auto& joints : ode_->freeze_cycle)
    for (auto& c : joints) c = s.freeze_cycle.at(f++);
  time_s_ = s.time_s;
  cycle_ = s.cycle;
}

std::uint64_t World::StateHash() const {
  std::uint64_t h = core::kFnv1a64Offset;
  for (const BodyState& b : Save().bodies) {
    for (int i = 0; i < 3; ++i) FnvDouble(&h, b.p_W[i]);
    FnvDouble(&h, b.q_WB.w());
    FnvDouble(&h, b.q_WB.x());
    FnvDouble(&h, b.q_WB.y());
    FnvDouble(&h, b.q_WB.z());
    for (int i = 0; i < 3; ++i) FnvDouble(&h, b.v_W[i]);
    for (int i = 0; i < 3; ++i) FnvDouble(&h, b.w_W[i]);
  }
  FnvDouble(&h, time_s_);
  return h;
}

}  // namespace sim
