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

const char* to_string(SimulationResult::Status s) {
  return s == SimulationResult::Status::Completed ? "completed" : "cancelled";
}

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
  std::vector<std::unique_ptr<btMultiBody>> bodies;           // one per piece
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // one per face
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  ~World() {
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    for (auto& b : bodies) world.removeMultiBody(b.get());
  }
};

}  // namespace

SimulationResult simulate_net(const Net& net, const SimulateOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  if (o.steps < 1) throw UsageError("simulate: steps must be at least 1");
  if (!(o.thickness_mm > 0)) throw UsageError("simulate: thickness must be positive");
  if (!(o.density_g_per_cm3 > 0)) throw UsageError("simulate: density must be positive");
  if (!(o.time_step_s > 0)) throw UsageError("simulate: time step must be positive");
  if (!(o.fold_fraction > 0 && o.fold_fraction <= 1)) throw UsageError("simulate: fold fraction must be in (0, 1]");
  if (o.substeps < 1) throw UsageError("simulate: substeps must be at least 1");
  if (o.solver_iterations < 1 || o.fallback_iterations < 1) throw UsageError("simulate: solver iterations must be at least 1");
  if (!(o.limit_slack_deg >= 0)) throw UsageError("simulate: limit slack must not be negative");
  if (!(o.motor_strength > 0)) throw UsageError("simulate: motor strength must be positive");
  if (o.keyframe_every < 1) throw UsageError("simulate: keyframe interval must be at least 1");
  const int nf = net.num_faces();
  if (nf == 0) throw InputError("", "net has no faces");

  const ArticulatedNet an = make_articulated_net(net, 0.0);
  std::vector<Rigid> flat;
  an.pose(FoldPath::Linear, 0.0, flat);

  // Units: Bullet's tolerances suit objects of size ~1-10, so one simulation length unit is a
  // tenth of the bounding-box diagonal, centred on the box; one mass unit is the mean face mass.
  const auto& V = net.mesh.vertices;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& v : V) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const Vec3 c0 = 0.5 * (lo + hi);
  const double diag = std::max(norm(hi - lo), 1e-9);
  const double u = diag / 10.0;
  const double h = 0.5 * o.thickness_mm / u;  // half thickness, simulation units
  // The hull is inflated by Bullet's margin: keep it a small fraction of the thickness and add
  // it back when reporting gaps.
  const double margin = 0.05 * h;

  SimulationResult res;
  res.time_step_s = o.time_step_s;
  res.contact_depth_mm = o.contact_depth_mm > 0 ? o.contact_depth_mm : 0.5 * o.thickness_mm;
  res.ignore_radius_mm = o.ignore_radius_mm > 0 ? o.ignore_radius_mm : std::max(5 * o.thickness_mm, 0.01 * diag);

  std::vector<Vec3> centroid(nf), normal(nf);
  std::vector<double> mass_g(nf);
  for (int f = 0; f < nf; ++f) {
    const Face& t = net.mesh.faces[f];
    centroid[f] = (1.0 / 3.0) * (V[t[0]] + V[t[1]] + V[t[2]]);
    const Vec3 n = cross(V[t[1]] - V[t[0]], V[t[2]] - V[t[0]]);
    normal[f] = normalized(n);
    mass_g[f] = o.density_g_per_cm3 * 1e-3 * 0.5 * norm(n) * o.thickness_mm;  // g/mm^3 * mm^3
    res.total_mass_g += mass_g[f];
  }
  const double mass_unit = std::max(res.total_mass_g / nf, 1e-30);

  auto W = std::make_unique<World>(o.solver == SimSolver::Exact);
  DetectOnDemandWorld& world = W->world;
  world.setGravity(o.gravity ? btVector3(0, 0, btScalar(-9810.0 / u)) : btVector3(0, 0, 0));
  btContactSolverInfo& si = world.getSolverInfo();
  // The exact solver runs sequential impulse only in steps where its LCP fails (mostly when
  // every joint is at rest at its target, a degenerate LCP): few iterations do there.
  si.m_numIterations = o.solver == SimSolver::Exact ? o.fallback_iterations : o.solver_iterations;

  // Face frames: principal axes of inertia about the centroid (Featherstone links assume a
  // diagonal inertia tensor in the link frame).
  std::vector<btMatrix3x3> principal(nf);  // link frame -> mesh frame
  std::vector<double> face_mass(nf);
  std::vector<btVector3> face_inertia(nf);
  for (int f = 0; f < nf; ++f) {
    const Face& t = net.mesh.faces[f];
    const double m = mass_g[f] / mass_unit;
    face_mass[f] = m;
    double C[3][3] = {};
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = (1.0 / u) * (V[t[k]] - centroid[f]);
      const double dv[3] = {d.x, d.y, d.z};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) C[i][j] += m / 12.0 * dv[i] * dv[j];
    }
    const double nv[3] = {normal[f].x, normal[f].y, normal[f].z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) C[i][j] += m * (4 * h * h) / 12.0 * nv[i] * nv[j];
    const double tr = C[0][0] + C[1][1] + C[2][2];
    btMatrix3x3 I;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) I[i][j] = btScalar((i == j ? tr : 0.0) - C[i][j]);
    btMatrix3x3 rot;
    rot.setIdentity();
    I.diagonalize(rot, btScalar(1e-9), 64);  // I_old = rot * I_diag * rot^T
    principal[f] = rot;
    face_inertia[f] = btVector3(I[0][0], I[1][1], I[2][2]);

    auto shape = std::make_unique<btConvexHullShape>();
    const btMatrix3x3 toBody = rot.transpose();
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = (1.0 / u) * (V[t[k]] - centroid[f]);
      for (double side : {-1.0, 1.0}) shape->addPoint(toBody * bt(d + side * h * normal[f]), false);
    }
    shape->recalcLocalAabb();
    shape->setMargin(btScalar(margin));
    W->shapes.push_back(std::move(shape));
  }
  // Link frame of face f in the flat layout (simulation units, world).
  auto flat_frame = [&](int f) {
    btTransform T;
    T.setBasis(bt_matrix(flat[f].R) * principal[f]);
    T.setOrigin(bt((1.0 / u) * (flat[f].apply(centroid[f]) - c0)));
    return T;
  };

  // One multibody per piece: its root face is the fixed base, every other face a link on a
  // revolute joint to its parent. Links are numbered parents first (an.order), as Featherstone's
  // recursions require.
  std::vector<int> body_of(nf, -1), link_of(nf, -1);
  std::vector<int> piece_root;
  std::vector<int> links_in_body;
  for (int f : an.order) {
    if (net.parent[f] < 0) {
      body_of[f] = static_cast<int>(piece_root.size());
      piece_root.push_back(f);
      links_in_body.push_back(0);
    } else {
      body_of[f] = body_of[net.parent[f]];
      link_of[f] = links_in_body[body_of[f]]++;
    }
  }
  std::vector<std::vector<int>> children(nf);
  for (int f = 0; f < nf; ++f)
    if (net.parent[f] >= 0) children[net.parent[f]].push_back(f);
  for (std::size_t b = 0; b < piece_root.size(); ++b) {
    const int r = piece_root[b];
    auto mb = std::make_unique<btMultiBody>(links_in_body[b], btScalar(face_mass[r]), face_inertia[r], true, false);
    mb->setBaseWorldTransform(flat_frame(r));
    W->bodies.push_back(std::move(mb));
  }

  struct Hinge {
    int face;
    btMultiBody* body;
    int link;
    double target;  // joint coordinate at the folded state (= the net's fold angle)
    double omega;   // reference speed (rad/s)
    double max_impulse;
    btMultiBodyJointMotor* motor = nullptr;
  };
  std::vector<Hinge> hinges;
  const double T_fold = o.fold_fraction * o.steps * o.time_step_s;
  const double omega_max = an.max_abs_theta / T_fold;
  for (int f : an.order) {
    const int p = net.parent[f];
    if (p < 0) continue;
    btMultiBody* mb = W->bodies[body_of[f]].get();
    const btTransform Tp = flat_frame(p), Tf = flat_frame(f);
    // The hinge line in the flat layout; the joint coordinate q turns f about it right-handedly,
    // as ArticulatedNet::compose_hinge does, so q = 0 is flat and q = theta folded.
    const Vec3 ad = an.axis_dir[f];
    const Vec3 ax = normalized(Vec3{flat[f].R[0] * ad.x + flat[f].R[1] * ad.y + flat[f].R[2] * ad.z,
                                    flat[f].R[3] * ad.x + flat[f].R[4] * ad.y + flat[f].R[5] * ad.z,
                                    flat[f].R[6] * ad.x + flat[f].R[7] * ad.y + flat[f].R[8] * ad.z});
    const btVector3 ap = bt((1.0 / u) * (flat[f].apply(an.axis_point[f]) - c0));
    const btMatrix3x3 rel = Tf.getBasis().transpose() * Tp.getBasis();  // parent frame -> this frame
    btQuaternion q_rel;
    rel.getRotation(q_rel);
    mb->setupRevolute(link_of[f], btScalar(face_mass[f]), face_inertia[f], net.parent[p] < 0 ? -1 : link_of[p], q_rel,
                      Tf.getBasis().transpose() * bt(ax), Tp.getBasis().transpose() * (ap - Tp.getOrigin()),
                      Tf.getBasis().transpose() * (Tf.getOrigin() - ap), true);
    const double theta = net.fold_angle[f];
    // Motor strength: enough impulse per step to bring the whole subtree to full speed at once.
    double I_sub = 0;
    std::vector<int> stack{f};
    while (!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      const Vec3 cg = (1.0 / u) * (flat[g].apply(centroid[g]) - c0);
      const Vec3 d = cg - fk(ap);
      const Vec3 rr = d - dot(d, ax) * ax;
      I_sub += face_mass[g] * squared_norm(rr) + face_inertia[g].length();
      for (int c : children[g]) stack.push_back(c);
    }
    const double omega = o.control == FoldPath::Uniform ? omega_max : std::abs(theta) / T_fold;
    const double max_impulse = o.motor_strength * I_sub * std::max(omega_max, 1e-6);
    hinges.push_back({f, mb, link_of[f], theta, omega, max_impulse});
    res.hinge_face.push_back(f);
    res.target_deg.push_back(theta * 180.0 / M_PI);
  }
  for (auto& mb : W->bodies) {
    mb->finalizeMultiDof();
    mb->setHasSelfCollision(true);  // faces of one piece collide, except hinge neighbours
    mb->setLinearDamping(0);
    mb->setAngularDamping(0);
    mb->setCanSleep(false);
  }

  // Colliders: one per face, the prism in the link frame. Roots are static (a piece's fixed
  // base): root-root pairs are never tested.
  W->colliders.resize(nf);
  for (int f = 0; f < nf; ++f) {
    btMultiBody* mb = W->bodies[body_of[f]].get();
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, link_of[f]);
    col->setCollisionShape(W->shapes[f].get());
    col->setWorldTransform(flat_frame(f));
    col->setUserIndex(f);
    // Detection only: the faces pass through each other and we record the first contact, which
    // is what the certified checker decides (a responding contact would jam the motors).
    col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    const bool is_root = link_of[f] < 0;
    world.addCollisionObject(col.get(), is_root ? int(btBroadphaseProxy::StaticFilter) : int(btBroadphaseProxy::DefaultFilter),
                             is_root ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                     : int(btBroadphaseProxy::AllFilter));
    if (is_root) mb->setBaseCollider(col.get());
    else mb->getLink(link_of[f]).m_collider = col.get();
    W->colliders[f] = std::move(col);
  }
  for (auto& mb : W->bodies) world.addMultiBody(mb.get());
  // Motors drive every joint along its reference; limits at [min(0, theta), max(0, theta)] stop
  // it at the flat and folded states.
  // The limits sit limit_slack_deg outside the reference's range: a limit row coinciding with
  // the motor row of the same joint would make the exact solver's LCP matrix singular.
  const double slack = o.limit_slack_deg * M_PI / 180.0;
  for (Hinge& hg : hinges) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(hg.body, hg.link, btScalar(0), btScalar(hg.max_impulse));
    hg.motor = motor.get();
    world.addMultiBodyConstraint(motor.get());
    W->constraints.push_back(std::move(motor));
    auto limit = std::make_unique<NearLimitConstraint>(hg.body, hg.link, btScalar(std::min(0.0, hg.target) - slack),
                                                       btScalar(std::max(0.0, hg.target) + slack), btScalar(0.5 * slack));
    world.addMultiBodyConstraint(limit.get());
    W->constraints.push_back(std::move(limit));
  }

  // Face pose (mesh coordinates -> world, mm) from its collider.
  auto face_pose = [&](int f) {
    const btTransform& T = W->colliders[f]->getWorldTransform();
    const btMatrix3x3 R = T.getBasis() * principal[f].transpose();
    Rigid r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.R[3 * i + j] = R[i][j];
    const Vec3 Rc = r.apply(centroid[f]);  // r.T is still zero here
    r.T = u * fk(T.getOrigin()) + c0 - Rc;
    return r;
  };

  // Joint coordinates -> link and collider transforms (what stepSimulation does at its end).
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  auto place_colliders = [&]() {
    for (auto& mb : W->bodies) {
      mb->forwardKinematics(scratch_q, scratch_v);
      mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
    }
  };

  // The folded configuration (every joint at its fold angle) must put every face back on the
  // mesh: this checks the joint frames against the net's angles.
  for (const Hinge& hg : hinges) hg.body->setJointPos(hg.link, btScalar(hg.target));
  place_colliders();
  double fold_check_mm = 0;
  for (int f = 0; f < nf; ++f) {
    const Rigid r = face_pose(f);
    for (int k : net.mesh.faces[f]) fold_check_mm = std::max(fold_check_mm, norm(r.apply(V[k]) - V[k]));
  }
  if (fold_check_mm > 1e-3 * diag)
    throw InputError("", "fold angles do not match the mesh (folded net is " + std::to_string(fold_check_mm) +
                             " mm off the model)");
  for (const Hinge& hg : hinges) hg.body->setJointPos(hg.link, 0);
  place_colliders();


  // Contact filtering data: mesh vertices shared by each pair of faces, and hinge neighbours.
  auto shared_vertices = [&](int a, int b) {
    std::vector<int> s;
    for (int i : net.mesh.faces[a])
      for (int j : net.mesh.faces[b])
        if (i == j) s.push_back(i);
    return s;
  };
  std::map<std::pair<int, int>, std::size_t> seen_pairs;

  // The shared hinge clock tau(t): tau = t, or eased as T (x - sin(2 pi x) / (2 pi)), x = t / T.
  auto clock = [&](double t) {
    if (!o.smooth_start_stop) return t;
    const double x = std::min(t / T_fold, 1.0);
    return T_fold * (x - std::sin(2 * M_PI * x) / (2 * M_PI));
  };
  auto record_angles = [&]() {
    std::vector<double> row(hinges.size());
    for (std::size_t i = 0; i < hinges.size(); ++i)
      row[i] = hinges[i].body->getJointPos(hinges[i].link) * 180.0 / M_PI;
    res.angle_deg.push_back(std::move(row));
  };
  std::vector<Rigid> ideal;
  auto record_keyframe = [&](int step) {
    std::vector<Rigid> pose(nf);
    for (int f = 0; f < nf; ++f) pose[f] = face_pose(f);
    an.pose(o.control, std::min(1.0, clock(step * o.time_step_s) / T_fold), ideal);
    for (int f = 0; f < nf; ++f)
      for (int k : net.mesh.faces[f])
        res.max_path_deviation_mm = std::max(res.max_path_deviation_mm, norm(pose[f].apply(V[k]) - ideal[f].apply(V[k])));
    res.keyframe_step.push_back(step);
    res.keyframe_pose.push_back(std::move(pose));
  };
  auto detect_contacts = [&](int step) {
    world.detect = true;
    world.performDiscreteCollisionDetection();
    world.detect = false;
    btDispatcher* d = world.getDispatcher();
    for (int m = 0; m < d->getNumManifolds(); ++m) {
      const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
      int a = pm->getBody0()->getUserIndex(), b = pm->getBody1()->getUserIndex();
      for (int k = 0; k < pm->getNumContacts(); ++k) {
        const btManifoldPoint& pt = pm->getContactPoint(k);
        const double depth = -(pt.getDistance() + 2 * margin) * u;
        if (depth <= res.contact_depth_mm) continue;
        Vec3 pa = u * fk(pt.getPositionWorldOnA()) + c0, pb = u * fk(pt.getPositionWorldOnB()) + c0;
        // Ignore touching at what the faces share in the model (a net vertex they fold around,
        // or the vertices / edge where a cut closes), on both faces.
        const std::vector<int> sv = shared_vertices(a, b);
        if (!sv.empty()) {
          const Rigid Ra = face_pose(a), Rb = face_pose(b);
          auto near = [&](const Rigid& R, Vec3 p) {
            if (sv.size() == 1) return norm(p - R.apply(V[sv[0]])) < res.ignore_radius_mm;
            return point_segment_distance(p, R.apply(V[sv[0]]), R.apply(V[sv[1]])) < res.ignore_radius_mm;
          };
          if (near(Ra, pa) && near(Rb, pb)) continue;
        }
        int fa = a, fb = b;
        if (fa > fb) std::swap(fa, fb);
        if (seen_pairs.count({fa, fb})) continue;
        SimContact c{fa, fb, step, depth, 0.5 * (pa + pb)};
        seen_pairs[{fa, fb}] = res.contacts.size();
        res.contacts.push_back(c);
        if (!res.first_contact) res.first_contact = c;
      }
    }
  };

  record_angles();
  record_keyframe(0);
  detect_contacts(0);
  const int report_every = std::max(1, o.steps / 50);
  for (int step = 1; step <= o.steps; ++step) {
    if (o.cancel && o.cancel->cancelled()) {
      res.status = SimulationResult::Status::Cancelled;
      break;
    }
    const double h_sub = o.time_step_s / o.substeps;
    for (int s = 1; s <= o.substeps; ++s) {
      const double t_next = clock((step - 1) * o.time_step_s + s * h_sub);
      for (const Hinge& hg : hinges) {
        // Joint velocity this step = (ref - q) / h_sub: the motor reaches the reference at its end.
        const double ref = std::copysign(std::min(hg.omega * t_next, std::abs(hg.target)), hg.target);
        hg.motor->setPositionTarget(btScalar(ref), 1);
        hg.motor->setVelocityTarget(0, 1);
      }
      world.stepSimulation(btScalar(h_sub), 0);  // exactly one Bullet step of h_sub
    }
    res.steps = step;
    record_angles();
    if (step % o.keyframe_every == 0 || step == o.steps) record_keyframe(step);
    detect_contacts(step);
    if (step % report_every == 0)
      report(o.progress, "simulate", double(step) / o.steps,
             "step " + std::to_string(step) + (res.first_contact ? ", contact" : ""));
  }
  if (res.keyframe_step.back() != res.steps) record_keyframe(res.steps);

  if (W->mlcp) res.solver_fallbacks = W->mlcp->getNumFallbacks();
  const std::vector<double>& last = res.angle_deg.back();
  for (std::size_t i = 0; i < hinges.size(); ++i)
    res.max_angle_error_deg = std::max(res.max_angle_error_deg, std::abs(last[i] - res.target_deg[i]));
  res.reached_folded = res.status == SimulationResult::Status::Completed &&
                       res.max_angle_error_deg <= o.angle_tolerance_deg;
  for (int f = 0; f < nf; ++f) {
    const Rigid r = face_pose(f);
    for (int k : net.mesh.faces[f]) res.max_vertex_error_mm = std::max(res.max_vertex_error_mm, norm(r.apply(V[k]) - V[k]));
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

}  // namespace foldkit
