// pin_bench: Pinocchio's numeric C++ on the quantities nnosc generates, timed.
//
// Built on first use of `nnosc bench` (nnosc.runtime.bench) against the
// installed pin wheel (headers and libpinocchio_default only: the wheel has no
// urdfdom headers, so the model comes from Python's pinocchio.buildModelFromUrdf
// as text and is rebuilt here joint by joint, the same model to the last bit).
// Reads on standard input, one item a line, a key and its values:
//
//   gravity gx gy gz
//   joint TYPE PARENT ax ay az  R00 R01 .. R22  px py pz     (placement in the parent)
//   inertia m  cx cy cz  I00 I01 .. I22                       (of the last joint)
//   frame PARENT R00 .. R22 px py pz                          (the tip, in its joint)
//   armature a1 .. an      viscous ..   coulomb ..   stiction ..   stribeck ..
//   q ..   qd ..   tau ..
//
// TYPE is one of RX RY RZ R (revolute about the axis) PX PY PZ P.
//
// Usage:  pin_bench REPEAT
//
// Prints one JSON object: "values" (the results for that input, column-major
// matrices) and "us" (per quantity, the microseconds per call of 5 batches of
// REPEAT calls each). Quantities, all with the model's armature:
//   fd     ABA on tau - tau_f(qd), tau_f the friction (6) of the generated fd
//   M      CRBA (upper triangle, as Pinocchio fills it)
//   Cqd    computeCoriolisMatrix(q, qd) * qd
//   g      computeGeneralizedGravity
//   J      computeFrameJacobian, LOCAL_WORLD_ALIGNED (the basic Jacobian)
//   opspace  CRBA + nonLinearEffects + frame Jacobian + Jdot qd (frame
//          classical acceleration at qdd = 0) + LU of J + M_x = J^-T M J^-1 +
//          h_x = J^-T h - M_x Jdot qd: the basic-Jacobian M_x and B_x xd + g_x
//
// Errors: one line on stderr starting with "error: ", exit status 2.

#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/aba.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

[[noreturn]] void fail(const std::string& msg) {
  std::cerr << "error: " << msg << std::endl;
  std::exit(2);
}

volatile double sink;

// Microseconds per call of 5 batches of `reps` calls (after one warm-up batch).
std::vector<double> batches(const std::function<double()>& f, long reps) {
  std::vector<double> out;
  for (int b = -1; b < 5; ++b) {
    double acc = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (long r = 0; r < reps; ++r) acc += f();
    auto t1 = std::chrono::steady_clock::now();
    sink = acc;
    if (b >= 0) out.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / reps);
  }
  return out;
}

void print_array(const double* p, long n) {
  std::printf("[");
  for (long i = 0; i < n; ++i) std::printf("%s%.17g", i ? ", " : "", p[i]);
  std::printf("]");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) fail("usage: pin_bench REPEAT (model and inputs on stdin)");
  const long reps = std::atol(argv[1]);
  if (reps < 1) fail("REPEAT must be a positive integer");

  pinocchio::Model model;
  std::map<std::string, Vec> in;
  bool have_frame = false;
  pinocchio::FrameIndex fid = 0;
  std::string line;
  auto numbers = [](std::istringstream& ss) {
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    return v;
  };
  auto placement = [](const double* r) {
    Eigen::Matrix3d R;
    R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
    return pinocchio::SE3(R, Eigen::Vector3d(r[9], r[10], r[11]));
  };
  while (std::getline(std::cin, line)) {
    std::istringstream ss(line);
    std::string key;
    if (!(ss >> key)) continue;
    if (key == "joint") {
      std::string type;
      int parent;
      if (!(ss >> type >> parent)) fail("bad joint line");
      std::vector<double> v = numbers(ss);
      if (v.size() != 15 || parent < 0 || parent >= static_cast<int>(model.njoints)) fail("bad joint line");
      const Eigen::Vector3d axis(v[0], v[1], v[2]);
      const pinocchio::SE3 M = placement(&v[3]);
      const std::string name = "joint" + std::to_string(model.njoints);
      if (type == "RX") model.addJoint(parent, pinocchio::JointModelRX(), M, name);
      else if (type == "RY") model.addJoint(parent, pinocchio::JointModelRY(), M, name);
      else if (type == "RZ") model.addJoint(parent, pinocchio::JointModelRZ(), M, name);
      else if (type == "R") model.addJoint(parent, pinocchio::JointModelRevoluteUnaligned(axis), M, name);
      else if (type == "PX") model.addJoint(parent, pinocchio::JointModelPX(), M, name);
      else if (type == "PY") model.addJoint(parent, pinocchio::JointModelPY(), M, name);
      else if (type == "PZ") model.addJoint(parent, pinocchio::JointModelPZ(), M, name);
      else if (type == "P") model.addJoint(parent, pinocchio::JointModelPrismaticUnaligned(axis), M, name);
      else fail("unsupported joint type '" + type + "'");
    } else if (key == "inertia") {
      std::vector<double> v = numbers(ss);
      if (v.size() != 13 || model.njoints < 2) fail("bad inertia line");
      Eigen::Matrix3d I;
      I << v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12];
      model.appendBodyToJoint(model.njoints - 1, pinocchio::Inertia(v[0], Eigen::Vector3d(v[1], v[2], v[3]), I),
                              pinocchio::SE3::Identity());
    } else if (key == "frame") {
      int parent;
      if (!(ss >> parent)) fail("bad frame line");
      std::vector<double> v = numbers(ss);
      if (v.size() != 12 || parent < 0 || parent >= static_cast<int>(model.njoints)) fail("bad frame line");
      fid = model.addFrame(pinocchio::Frame("tip", parent, placement(v.data()), pinocchio::OP_FRAME));
      have_frame = true;
    } else if (key == "gravity") {
      std::vector<double> v = numbers(ss);
      if (v.size() != 3) fail("bad gravity line");
      model.gravity.linear(Eigen::Vector3d(v[0], v[1], v[2]));
    } else {
      std::vector<double> v = numbers(ss);
      in[key] = Eigen::Map<Vec>(v.data(), static_cast<Eigen::Index>(v.size()));
    }
  }
  if (!have_frame) fail("missing the tip frame");
  const int n = model.nv;
  if (model.nq != n || n < 1) fail("pin_bench handles revolute and prismatic joints only (nq == nv)");
  for (const char* k : {"armature", "viscous", "coulomb", "stiction", "stribeck", "q", "qd", "tau"}) {
    if (!in.count(k)) fail(std::string("missing input '") + k + "'");
    if (in[k].size() != n) fail(std::string("input '") + k + "' needs " + std::to_string(n) + " numbers");
  }
  model.armature = in["armature"];
  const Vec vis = in["viscous"], cou = in["coulomb"], sti = in["stiction"], dec = in["stribeck"];
  const Vec q = in["q"], qd = in["qd"], tau = in["tau"];
  pinocchio::Data data(model);

  // Friction (6), as generated: viscous + (Coulomb + Stribeck stiction) sgn(qd).
  auto friction = [&](const Vec& v) -> Vec {
    Eigen::ArrayXd sgn = v.array().sign();
    return (vis.array() * v.array() + (cou.array() + sti.array() * (-dec.array() * v.array().square()).exp()) * sgn)
        .matrix();
  };

  Vec qdd(n), cqd(n), hx(n), jdqd(6), tau_eff(n), zero = Vec::Zero(n);
  Mat J(6, n), Mx(6, 6), M(n, n), Jinv(6, 6);
  Eigen::PartialPivLU<Mat> lu(6);

  auto f_fd = [&]() {
    tau_eff = tau - friction(qd);
    qdd = pinocchio::aba(model, data, q, qd, tau_eff);
    return qdd[0];
  };
  auto f_M = [&]() { return pinocchio::crba(model, data, q)(0, 0); };
  auto f_Cqd = [&]() {
    cqd.noalias() = pinocchio::computeCoriolisMatrix(model, data, q, qd) * qd;
    return cqd[0];
  };
  auto f_g = [&]() { return pinocchio::computeGeneralizedGravity(model, data, q)[0]; };
  auto f_J = [&]() {
    J.setZero();
    pinocchio::computeFrameJacobian(model, data, q, fid, pinocchio::LOCAL_WORLD_ALIGNED, J);
    return J(0, 0);
  };
  auto f_opspace = [&]() {
    pinocchio::crba(model, data, q);
    M = data.M;
    M.triangularView<Eigen::StrictlyLower>() = M.transpose();
    pinocchio::nonLinearEffects(model, data, q, qd);  // h = C qd + g, in data.nle
    J.setZero();
    pinocchio::computeFrameJacobian(model, data, q, fid, pinocchio::LOCAL_WORLD_ALIGNED, J);
    pinocchio::forwardKinematics(model, data, q, qd, zero);
    jdqd = pinocchio::getFrameClassicalAcceleration(model, data, fid, pinocchio::LOCAL_WORLD_ALIGNED).toVector();
    lu.compute(J);
    Jinv = lu.inverse();
    Mx.noalias() = Jinv.transpose() * M * Jinv;
    hx.noalias() = Jinv.transpose() * data.nle;
    hx.noalias() -= Mx * jdqd;
    return Mx(0, 0) + hx[0];
  };

  // Results for the given input (also the warm-up).
  f_fd();
  Vec out_fd = qdd;
  f_M();
  Mat out_M = data.M;
  out_M.triangularView<Eigen::StrictlyLower>() = out_M.transpose();
  f_Cqd();
  Vec out_Cqd = cqd;
  Vec out_g = pinocchio::computeGeneralizedGravity(model, data, q);
  f_J();
  Mat out_J = J;
  f_opspace();
  Mat out_Mx = Mx;
  Vec out_hx = hx;

  const std::vector<std::pair<const char*, std::function<double()>>> cases = {
      {"fd", f_fd}, {"M", f_M}, {"Cqd", f_Cqd}, {"g", f_g}, {"J", f_J}, {"opspace", f_opspace}};
  std::map<std::string, std::vector<double>> us;
  for (const auto& c : cases) us[c.first] = batches(c.second, reps);

  std::printf("{\"pinocchio\": \"%s\", \"values\": {", PINOCCHIO_VERSION);
  const std::vector<std::pair<const char*, std::pair<const double*, long>>> vals = {
      {"fd", {out_fd.data(), n}},       {"M", {out_M.data(), n * n}},   {"Cqd", {out_Cqd.data(), n}},
      {"g", {out_g.data(), n}},         {"J", {out_J.data(), 6L * n}},  {"Mx", {out_Mx.data(), 36}},
      {"hx", {out_hx.data(), 6}}};
  for (size_t i = 0; i < vals.size(); ++i) {
    std::printf("%s\"%s\": ", i ? ", " : "", vals[i].first);
    print_array(vals[i].second.first, vals[i].second.second);
  }
  std::printf("}, \"us\": {");
  size_t i = 0;
  for (const auto& c : cases) {
    std::printf("%s\"%s\": ", i++ ? ", " : "", c.first);
    print_array(us[c.first].data(), 5);
  }
  std::printf("}}\n");
  return 0;
}
