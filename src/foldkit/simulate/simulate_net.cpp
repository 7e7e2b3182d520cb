#include "foldkit/simulate/simulate_net.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "foldkit/error.hpp"

namespace foldkit {

const char* to_string(SimSolver s) { return s == SimSolver::Exact ? "exact" : "iterative"; }

SimSolver sim_solver_from_string(const std::string& s) {
  if (s == "exact") return SimSolver::Exact;
  if (s == "iterative") return SimSolver::Iterative;
  throw UsageError("simulate: unknown solver '" + s + "' (exact or iterative)");
}

namespace {

btVector3 bt(Vec3 v) { return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z)); }
Vec3 fk(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btMatrix3x3 bt_matrix(const double* R) {
  return btMatrix3x3(btScalar(R[0]), btScalar(R[1]), btScalar(R[2]), btScalar(R[3]), btScalar(R[4]), btScalar(R[5]),
                     btScalar(R[6]), btScalar(R[7]), btScalar(R[8]));
}

double point_segment_distance(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double L2 = squared_norm(ab);
  const double s = L2 > 0 ? std::clamp(dot(p - a, ab) / L2, 0.0, 1.0) : 0.0;
  return norm(p - (a + s * ab));
}

// Contacts never respond (see below), so collision detection runs only when asked for, once per
// simulation step, not in every Bullet step.
struct DetectOnDemandWorld : btMultiBodyDynamicsWorld {
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  bool detect = false;
  void performDiscreteCollisionDetection() override {
    if (detect) btMultiBodyDynamicsWorld::performDiscreteCollisionDetection();
  }
};

// Bullet's Dantzig solver rejects a step whose impulses exceed 1000 (it then falls back to
// sequential impulse). Heavy subtrees in our units need larger impulses; only non-finite ones
// are wrong.
struct UnboundedDantzigSolver : btDantzigSolver {
  UnboundedDantzigSolver() { m_acceptableUpperLimitSolution = btScalar(BT_LARGE_FLOAT); }
};

// A joint limit that adds its two rows to a step only when the joint could reach a bound in it
// (within twice its current travel per step plus a guard). Far from its bounds a limit exerts
// no impulse anyway, and every row costs the exact solver quadratically.
struct NearLimitConstraint : btMultiBodyJointLimitConstraint {
  NearLimitConstraint(btMultiBody* body, int link, btScalar lower, btScalar upper, btScalar guard)
      : btMultiBodyJointLimitConstraint(body, link, lower, upper), guard(guard) {}
  btScalar guard;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const btScalar q = m_bodyA->getJointPos(m_linkA);
    const btScalar reach = 2 * btFabs(m_bodyA->getJointVel(m_linkA)) * info.m_timeStep + guard;
    if (q - getLowerBound() > reach && getUpperBound() - q > reach) return;
    btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  }
};

// Everything Bullet needs to outlive the world, removed from it in reverse order.
struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  // Exact: the motor, limit and (none here) contact rows of a step as one LCP, solved by
  // Dantzig's pivoting method. Iterative: sequential impulse, which on a long tree of light
  // leaves under heavy subtrees converges too slowly for the motors to track (docs/simulate.md).
  UnboundedDantzigSolver dantzig;
  btMultiBodyMLCPConstraintSolver* mlcp = nullptr;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<DetectOnDemandWorld> world_ptr;
  DetectOnDemandWorld& world;
  explicit World(bool exact)
      : solver(exact ? std::make_unique<btMultiBodyMLCPConstraintSolver>(&dantzig)
                     : std::make_unique<btMultiBodyConstraintSolver>()),
        world_ptr(std::make_unique<DetectOnDemandWorld>(&dispatcher, &broadphase, solver.get(), &config)),
        world(*world_ptr) {
    if (exact) mlcp = static_cast<btMultiBodyMLCPConstraintSolver*>(solver.get());
  }
  std::vector<std::unique_ptr<btConvexHullShape>> shapes;
  std::vector<std::unique_ptr<btMultiBody>> bodies;                 // one per piece
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // one per face
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  ~World() {
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    for (auto& b : bodies) world.removeMultiBody(b.get());
  }
};

void check_options(const SimulateOptions& o) {
  if (o.steps < 1) throw UsageError("simulate: steps must be at least 1");
  if (!(o.thickness_mm > 0)) throw UsageError("simulate: thickness must be positive");
  if (!(o.density_g_per_cm3 > 0)) throw UsageError("simulate: density must be positive");
  if (!(o.time_step_s > 0)) throw UsageError("simulate: time step must be positive");
  if (!(o.fold_fraction > 0 && o.fold_fraction <= 1)) throw UsageError("simulate: fold fraction must be in (0, 1]");
  if (o.substeps < 1) throw UsageError("simulate: substeps must be at least 1");
  if (o.solver_iterations < 1 || o.fallback_iterations < 1)
    throw UsageError("simulate: solver iterations must be at least 1");
  if (!(o.limit_slack_deg >= 0)) throw UsageError("simulate: limit slack must not be negative");
  if (!(o.motor_strength > 0)) throw UsageError("simulate: motor strength must be positive");
  if (o.keyframe_every < 1) throw UsageError("simulate: keyframe interval must be at least 1");
}

// A hinge: the joint of a non-root face to its parent, driven by a motor.
struct Hinge {
  int face;
  btMultiBody* body;
  int link;
  double target;  // joint coordinate at the folded state (= the net's fold angle)
  double omega;   // reference speed (rad/s)
  double max_impulse;
  btMultiBodyJointMotor* motor = nullptr;
};

// One simulation: the Bullet world built from the net (faces as thin prisms on revolute joints,
// one multibody per piece), stepped with every motor on the shared hinge clock, contacts detected
// after every step.
class FoldSimulation {
 public:
  FoldSimulation(const Net& net, const SimulateOptions& o)
      : net_(net), o_(o), nf_(net.num_faces()), V_(net.mesh.vertices), an_(make_articulated_net(net, 0.0)) {
    an_.pose(FoldPath::Linear, 0.0, flat_);
    measure_units();
    res_.time_step_s = o.time_step_s;
    res_.contact_depth_mm = o.contact_depth_mm > 0 ? o.contact_depth_mm : 0.5 * o.thickness_mm;
    res_.ignore_radius_mm = o.ignore_radius_mm > 0 ? o.ignore_radius_mm : std::max(5 * o.thickness_mm, 0.01 * diag_);
    measure_faces();
    build_world();
    check_folded_pose();
  }

  SimulationResult run();

 private:
  void measure_units();
  void measure_faces();
  void build_world();
  void add_face_shapes();
  void add_bodies();
  void add_hinges();
  void add_colliders();
  void add_motors_and_limits();
  void check_folded_pose();
  void step(int step);
  void detect_contacts(int step);
  void record_angles();
  void record_keyframe(int step);
  void finish();

  // Link frame of face f in the flat layout (simulation units, world).
  btTransform flat_frame(int f) const {
    btTransform T;
    T.setBasis(bt_matrix(flat_[f].R) * principal_[f]);
    T.setOrigin(bt((1.0 / u_) * (flat_[f].apply(centroid_[f]) - c0_)));
    return T;
  }

  // Face pose (mesh coordinates -> world, mm) from its collider.
  Rigid face_pose(int f) const {
    const btTransform& T = W_->colliders[f]->getWorldTransform();
    const btMatrix3x3 R = T.getBasis() * principal_[f].transpose();
    Rigid r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.R[3 * i + j] = R[i][j];
    const Vec3 Rc = r.apply(centroid_[f]);  // r.T is still zero here
    r.T = u_ * fk(T.getOrigin()) + c0_ - Rc;
    return r;
  }

  // Joint coordinates -> link and collider transforms (what stepSimulation does at its end).
  void place_colliders() {
    for (auto& mb : W_->bodies) {
      mb->forwardKinematics(scratch_q_, scratch_v_);
      mb->updateCollisionObjectWorldTransforms(scratch_q_, scratch_v_);
    }
  }

  // The shared hinge clock tau(t): tau = t, or eased as T (x - sin(2 pi x) / (2 pi)), x = t / T.
  double clock(double t) const {
    if (!o_.smooth_start_stop) return t;
    const double x = std::min(t / T_fold_, 1.0);
    return T_fold_ * (x - std::sin(2 * M_PI * x) / (2 * M_PI));
  }

  // Largest deviation (mm) of a mesh vertex from where the model has it, over all faces.
  double max_vertex_offset_mm() const {
    double most = 0;
    for (int f = 0; f < nf_; ++f) {
      const Rigid r = face_pose(f);
      for (int k : net_.mesh.faces[f]) most = std::max(most, norm(r.apply(V_[k]) - V_[k]));
    }
    return most;
  }

  const Net& net_;
  const SimulateOptions& o_;
  bool timed_ = o_.stop.has_time_limit();
  std::chrono::steady_clock::time_point deadline_ = o_.stop.deadline_from(std::chrono::steady_clock::now());
  const int nf_;
  const std::vector<Vec3>& V_;
  const ArticulatedNet an_;
  std::vector<Rigid> flat_;
  SimulationResult res_;

  // Units: Bullet's tolerances suit objects of size ~1-10, so one simulation length unit is a
  // tenth of the bounding-box diagonal, centred on the box; one mass unit is the mean face mass.
  Vec3 c0_;
  double diag_ = 0, u_ = 0;
  double h_ = 0;       // half thickness, simulation units
  double margin_ = 0;  // Bullet's collision margin
  double mass_unit_ = 0;

  std::vector<Vec3> centroid_, normal_;
  std::vector<double> mass_g_;
  std::vector<btMatrix3x3> principal_;  // link frame -> mesh frame
  std::vector<double> face_mass_;
  std::vector<btVector3> face_inertia_;

  std::unique_ptr<World> W_;
  std::vector<int> body_of_, link_of_;
  std::vector<std::vector<int>> children_;
  std::vector<Hinge> hinges_;
  double T_fold_ = 0, omega_max_ = 0;

  btAlignedObjectArray<btQuaternion> scratch_q_;
  btAlignedObjectArray<btVector3> scratch_v_;
  std::map<std::pair<int, int>, std::size_t> seen_pairs_;
  std::vector<Rigid> ideal_;
};

void FoldSimulation::measure_units() {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& v : V_) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  c0_ = 0.5 * (lo + hi);
  diag_ = std::max(norm(hi - lo), 1e-9);
  u_ = diag_ / 10.0;
  h_ = 0.5 * o_.thickness_mm / u_;
  // The hull is inflated by Bullet's margin: keep it a small fraction of the thickness and add
  // it back when reporting gaps.
  margin_ = 0.05 * h_;
}

void FoldSimulation::measure_faces() {
  centroid_.resize(nf_);
  normal_.resize(nf_);
  mass_g_.resize(nf_);
  for (int f = 0; f < nf_; ++f) {
    const Face& t = net_.mesh.faces[f];
    centroid_[f] = (1.0 / 3.0) * (V_[t[0]] + V_[t[1]] + V_[t[2]]);
    const Vec3 n = cross(V_[t[1]] - V_[t[0]], V_[t[2]] - V_[t[0]]);
    normal_[f] = normalized(n);
    mass_g_[f] = o_.density_g_per_cm3 * 1e-3 * 0.5 * norm(n) * o_.thickness_mm;  // g/mm^3 * mm^3
    res_.total_mass_g += mass_g_[f];
  }
  mass_unit_ = std::max(res_.total_mass_g / nf_, 1e-30);
}

void FoldSimulation::build_world() {
  W_ = std::make_unique<World>(o_.solver == SimSolver::Exact);
  DetectOnDemandWorld& world = W_->world;
  world.setGravity(o_.gravity ? btVector3(0, 0, btScalar(-9810.0 / u_)) : btVector3(0, 0, 0));
  btContactSolverInfo& si = world.getSolverInfo();
  // The exact solver runs sequential impulse only in steps where its LCP fails (mostly when
  // every joint is at rest at its target, a degenerate LCP): few iterations do there.
  si.m_numIterations = o_.solver == SimSolver::Exact ? o_.fallback_iterations : o_.solver_iterations;
  add_face_shapes();
  add_bodies();
  add_hinges();
  for (auto& mb : W_->bodies) {
    mb->finalizeMultiDof();
    mb->setHasSelfCollision(true);  // faces of one piece collide, except hinge neighbours
    mb->setLinearDamping(0);
    mb->setAngularDamping(0);
    mb->setCanSleep(false);
  }
  add_colliders();
  for (auto& mb : W_->bodies) world.addMultiBody(mb.get());
  add_motors_and_limits();
}

// Face frames: principal axes of inertia about the centroid (Featherstone links assume a
// diagonal inertia tensor in the link frame), and each face's prism in its frame.
void FoldSimulation::add_face_shapes() {
  principal_.resize(nf_);
  face_mass_.resize(nf_);
  face_inertia_.resize(nf_);
  const double h = h_;
  for (int f = 0; f < nf_; ++f) {
    const Face& t = net_.mesh.faces[f];
    const double m = mass_g_[f] / mass_unit_;
    face_mass_[f] = m;
    double C[3][3] = {};
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = (1.0 / u_) * (V_[t[k]] - centroid_[f]);
      const double dv[3] = {d.x, d.y, d.z};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) C[i][j] += m / 12.0 * dv[i] * dv[j];
    }
    const double nv[3] = {normal_[f].x, normal_[f].y, normal_[f].z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) C[i][j] += m * (4 * h * h) / 12.0 * nv[i] * nv[j];
    const double tr = C[0][0] + C[1][1] + C[2][2];
    btMatrix3x3 I;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) I[i][j] = btScalar((i == j ? tr : 0.0) - C[i][j]);
    btMatrix3x3 rot;
    rot.setIdentity();
    I.diagonalize(rot, btScalar(1e-9), 64);  // I_old = rot * I_diag * rot^T
    principal_[f] = rot;
    face_inertia_[f] = btVector3(I[0][0], I[1][1], I[2][2]);

    auto shape = std::make_unique<btConvexHullShape>();
    const btMatrix3x3 toBody = rot.transpose();
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = (1.0 / u_) * (V_[t[k]] - centroid_[f]);
      for (double side : {-1.0, 1.0}) shape->addPoint(toBody * bt(d + side * h * normal_[f]), false);
    }
    shape->recalcLocalAabb();
    shape->setMargin(btScalar(margin_));
    W_->shapes.push_back(std::move(shape));
  }
}

// One multibody per piece: its root face is the fixed base, every other face a link on a
// revolute joint to its parent. Links are numbered parents first (an.order), as Featherstone's
// recursions require.
void FoldSimulation::add_bodies() {
  body_of_.assign(nf_, -1);
  link_of_.assign(nf_, -1);
  std::vector<int> piece_root;
  std::vector<int> links_in_body;
  for (int f : an_.order) {
    if (net_.parent[f] < 0) {
      body_of_[f] = static_cast<int>(piece_root.size());
      piece_root.push_back(f);
      links_in_body.push_back(0);
    } else {
      body_of_[f] = body_of_[net_.parent[f]];
      link_of_[f] = links_in_body[body_of_[f]]++;
    }
  }
  children_.assign(nf_, {});
  for (int f = 0; f < nf_; ++f)
    if (net_.parent[f] >= 0) children_[net_.parent[f]].push_back(f);
  for (std::size_t b = 0; b < piece_root.size(); ++b) {
    const int r = piece_root[b];
    auto mb = std::make_unique<btMultiBody>(links_in_body[b], btScalar(face_mass_[r]), face_inertia_[r], true, false);
    mb->setBaseWorldTransform(flat_frame(r));
    W_->bodies.push_back(std::move(mb));
  }
}

void FoldSimulation::add_hinges() {
  T_fold_ = o_.fold_fraction * o_.steps * o_.time_step_s;
  omega_max_ = an_.max_abs_theta / T_fold_;
  for (int f : an_.order) {
    const int p = net_.parent[f];
    if (p < 0) continue;
    btMultiBody* mb = W_->bodies[body_of_[f]].get();
    const btTransform Tp = flat_frame(p), Tf = flat_frame(f);
    // The hinge line in the flat layout; the joint coordinate q turns f about it right-handedly,
    // as ArticulatedNet::compose_hinge does, so q = 0 is flat and q = theta folded.
    const Vec3 ad = an_.axis_dir[f];
    const Rigid& F = flat_[f];
    const Vec3 ax =
        normalized(Vec3{F.R[0] * ad.x + F.R[1] * ad.y + F.R[2] * ad.z, F.R[3] * ad.x + F.R[4] * ad.y + F.R[5] * ad.z,
                        F.R[6] * ad.x + F.R[7] * ad.y + F.R[8] * ad.z});
    const btVector3 ap = bt((1.0 / u_) * (F.apply(an_.axis_point[f]) - c0_));
    const btMatrix3x3 rel = Tf.getBasis().transpose() * Tp.getBasis();  // parent frame -> this frame
    btQuaternion q_rel;
    rel.getRotation(q_rel);
    mb->setupRevolute(link_of_[f], btScalar(face_mass_[f]), face_inertia_[f], net_.parent[p] < 0 ? -1 : link_of_[p],
                      q_rel, Tf.getBasis().transpose() * bt(ax), Tp.getBasis().transpose() * (ap - Tp.getOrigin()),
                      Tf.getBasis().transpose() * (Tf.getOrigin() - ap), true);
    const double theta = net_.fold_angle[f];
    // Motor strength: enough impulse per step to bring the whole subtree to full speed at once.
    double I_sub = 0;
    std::vector<int> stack{f};
    while (!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      const Vec3 cg = (1.0 / u_) * (flat_[g].apply(centroid_[g]) - c0_);
      const Vec3 d = cg - fk(ap);
      const Vec3 rr = d - dot(d, ax) * ax;
      I_sub += face_mass_[g] * squared_norm(rr) + face_inertia_[g].length();
      for (int c : children_[g]) stack.push_back(c);
    }
    const double omega = o_.control == FoldPath::Uniform ? omega_max_ : std::abs(theta) / T_fold_;
    const double max_impulse = o_.motor_strength * I_sub * std::max(omega_max_, 1e-6);
    hinges_.push_back({f, mb, link_of_[f], theta, omega, max_impulse});
    res_.hinge_face.push_back(f);
    res_.target_deg.push_back(theta * 180.0 / M_PI);
  }
}

// Colliders: one per face, the prism in the link frame. Roots are static (a piece's fixed
// base): root-root pairs are never tested.
void FoldSimulation::add_colliders() {
  W_->colliders.resize(nf_);
  for (int f = 0; f < nf_; ++f) {
    btMultiBody* mb = W_->bodies[body_of_[f]].get();
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, link_of_[f]);
    col->setCollisionShape(W_->shapes[f].get());
    col->setWorldTransform(flat_frame(f));
    col->setUserIndex(f);
    // Detection only: the faces pass through each other and we record the first contact, which
    // is what the certified checker decides (a responding contact would jam the motors).
    col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    const bool is_root = link_of_[f] < 0;
    W_->world.addCollisionObject(col.get(),
                                 is_root ? int(btBroadphaseProxy::StaticFilter) : int(btBroadphaseProxy::DefaultFilter),
                                 is_root ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                         : int(btBroadphaseProxy::AllFilter));
    if (is_root) mb->setBaseCollider(col.get());
    else mb->getLink(link_of_[f]).m_collider = col.get();
    W_->colliders[f] = std::move(col);
  }
}

// Motors drive every joint along its reference; limits at [min(0, theta), max(0, theta)] stop
// it at the flat and folded states.
// The limits sit limit_slack_deg outside the reference's range: a limit row coinciding with
// the motor row of the same joint would make the exact solver's LCP matrix singular.
void FoldSimulation::add_motors_and_limits() {
  const double slack = o_.limit_slack_deg * M_PI / 180.0;
  for (Hinge& hg : hinges_) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(hg.body, hg.link, btScalar(0), btScalar(hg.max_impulse));
    hg.motor = motor.get();
    W_->world.addMultiBodyConstraint(motor.get());
    W_->constraints.push_back(std::move(motor));
    auto limit =
        std::make_unique<NearLimitConstraint>(hg.body, hg.link, btScalar(std::min(0.0, hg.target) - slack),
                                              btScalar(std::max(0.0, hg.target) + slack), btScalar(0.5 * slack));
    W_->world.addMultiBodyConstraint(limit.get());
    W_->constraints.push_back(std::move(limit));
  }
}

// The folded configuration (every joint at its fold angle) must put every face back on the
// mesh: this checks the joint frames against the net's angles. Leaves the joints flat.
void FoldSimulation::check_folded_pose() {
  for (const Hinge& hg : hinges_) hg.body->setJointPos(hg.link, btScalar(hg.target));
  place_colliders();
  const double fold_check_mm = max_vertex_offset_mm();
  if (fold_check_mm > 1e-3 * diag_)
    throw InputError(
        "", "fold angles do not match the mesh (folded net is " + std::to_string(fold_check_mm) + " mm off the model)");
  for (const Hinge& hg : hinges_) hg.body->setJointPos(hg.link, 0);
  place_colliders();
}

void FoldSimulation::record_angles() {
  std::vector<double> row(hinges_.size());
  for (std::size_t i = 0; i < hinges_.size(); ++i)
    row[i] = hinges_[i].body->getJointPos(hinges_[i].link) * 180.0 / M_PI;
  res_.angle_deg.push_back(std::move(row));
}

void FoldSimulation::record_keyframe(int step) {
  std::vector<Rigid> pose(nf_);
  for (int f = 0; f < nf_; ++f) pose[f] = face_pose(f);
  an_.pose(o_.control, std::min(1.0, clock(step * o_.time_step_s) / T_fold_), ideal_);
  for (int f = 0; f < nf_; ++f)
    for (int k : net_.mesh.faces[f])
      res_.max_path_deviation_mm =
          std::max(res_.max_path_deviation_mm, norm(pose[f].apply(V_[k]) - ideal_[f].apply(V_[k])));
  res_.keyframe_step.push_back(step);
  res_.keyframe_pose.push_back(std::move(pose));
}

// Records the first contact of every pair of faces whose prisms overlap deeper than the
// threshold, away from what the two faces share in the model.
void FoldSimulation::detect_contacts(int step) {
  DetectOnDemandWorld& world = W_->world;
  world.detect = true;
  world.performDiscreteCollisionDetection();
  world.detect = false;
  // Mesh vertices shared by a pair of faces.
  auto shared_vertices = [&](int a, int b) {
    std::vector<int> s;
    for (int i : net_.mesh.faces[a])
      for (int j : net_.mesh.faces[b])
        if (i == j) s.push_back(i);
    return s;
  };
  btDispatcher* d = world.getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    int a = pm->getBody0()->getUserIndex(), b = pm->getBody1()->getUserIndex();
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& pt = pm->getContactPoint(k);
      const double depth = -(pt.getDistance() + 2 * margin_) * u_;
      if (depth <= res_.contact_depth_mm) continue;
      Vec3 pa = u_ * fk(pt.getPositionWorldOnA()) + c0_, pb = u_ * fk(pt.getPositionWorldOnB()) + c0_;
      // Ignore touching at what the faces share in the model (a net vertex they fold around,
      // or the vertices / edge where a cut closes), on both faces.
      const std::vector<int> sv = shared_vertices(a, b);
      if (!sv.empty()) {
        const Rigid Ra = face_pose(a), Rb = face_pose(b);
        auto near = [&](const Rigid& R, Vec3 p) {
          if (sv.size() == 1) return norm(p - R.apply(V_[sv[0]])) < res_.ignore_radius_mm;
          return point_segment_distance(p, R.apply(V_[sv[0]]), R.apply(V_[sv[1]])) < res_.ignore_radius_mm;
        };
        if (near(Ra, pa) && near(Rb, pb)) continue;
      }
      int fa = a, fb = b;
      if (fa > fb) std::swap(fa, fb);
      if (seen_pairs_.count({fa, fb})) continue;
      SimContact c{fa, fb, step, depth, 0.5 * (pa + pb)};
      seen_pairs_[{fa, fb}] = res_.contacts.size();
      res_.contacts.push_back(c);
      if (!res_.first_contact) res_.first_contact = c;
    }
  }
}

// One simulation step: substeps Bullet steps, each motor's target on the hinge clock.
void FoldSimulation::step(int step) {
  const double h_sub = o_.time_step_s / o_.substeps;
  for (int s = 1; s <= o_.substeps; ++s) {
    const double t_next = clock((step - 1) * o_.time_step_s + s * h_sub);
    for (const Hinge& hg : hinges_) {
      // Joint velocity this step = (ref - q) / h_sub: the motor reaches the reference at its end.
      const double ref = std::copysign(std::min(hg.omega * t_next, std::abs(hg.target)), hg.target);
      hg.motor->setPositionTarget(btScalar(ref), 1);
      hg.motor->setVelocityTarget(0, 1);
    }
    W_->world.stepSimulation(btScalar(h_sub), 0);  // exactly one Bullet step of h_sub
  }
}

SimulationResult FoldSimulation::run() {
  record_angles();
  record_keyframe(0);
  detect_contacts(0);
  const int report_every = std::max(1, o_.steps / 50);
  for (int s = 1; s <= o_.steps; ++s) {
    if (o_.stop.cancelled()) {
      res_.status = Outcome::Cancelled;
      break;
    }
    if (timed_ && std::chrono::steady_clock::now() >= deadline_) {
      res_.status = Outcome::OutOfBudget;
      break;
    }
    step(s);
    res_.steps = s;
    record_angles();
    if (s % o_.keyframe_every == 0 || s == o_.steps) record_keyframe(s);
    detect_contacts(s);
    if (s % report_every == 0)
      report(o_.progress, "simulate", double(s) / o_.steps,
             "step " + std::to_string(s) + (res_.first_contact ? ", contact" : ""));
  }
  if (res_.keyframe_step.back() != res_.steps) record_keyframe(res_.steps);
  finish();
  return std::move(res_);
}

// How close the end state came to the folded model.
void FoldSimulation::finish() {
  if (W_->mlcp) res_.solver_fallbacks = W_->mlcp->getNumFallbacks();
  const std::vector<double>& last = res_.angle_deg.back();
  for (std::size_t i = 0; i < hinges_.size(); ++i)
    res_.max_angle_error_deg = std::max(res_.max_angle_error_deg, std::abs(last[i] - res_.target_deg[i]));
  res_.reached_folded = res_.status == Outcome::Found && res_.max_angle_error_deg <= o_.angle_tolerance_deg;
  res_.max_vertex_error_mm = max_vertex_offset_mm();
}

}  // namespace

SimulationResult simulate_net(const Net& net, const SimulateOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  check_options(o);
  if (net.num_faces() == 0) throw InputError("", "net has no faces");
  SimulationResult res = FoldSimulation(net, o).run();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

}  // namespace foldkit
