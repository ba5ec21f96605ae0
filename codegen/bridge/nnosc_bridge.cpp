// nnosc-bridge: Pinocchio's CasADi interface, driven from the command line.
//
// Loads a URDF, casts the model to casadi::SX, runs Pinocchio's templated
// algorithms on symbols and saves one serialized casadi::Function per
// quantity into an output folder. The Python side (nnosc.codegen.bridge)
// loads them with casadi.Function.load, which must be the same CasADi
// version this program was compiled against (both are pinned).
//
// Usage:
//   nnosc-bridge URDF TIP_FRAME OUT_DIR [ARMATURE_CSV]
//
// Writes into OUT_DIR:
//   pose.casadi        q -> (p [m] 3x1, R 3x3)        tip placement in world
//   J_basic.casadi     q -> J 6x6                      [v; omega], LOCAL_WORLD_ALIGNED
//   Jdot_basic.casadi  (q, qd) -> dJ/dt 6x6            same frame convention
//   M.casadi           q -> M 6x6 [kg m^2]             CRBA incl. armature, full
//   C.casadi           (q, qd) -> C 6x6                Pinocchio's Coriolis matrix
//   g.casadi           q -> g 6x1 [N m]                generalized gravity
//   nle.casadi         (q, qd) -> C qd + g 6x1
//   aba.casadi         (q, qd, tau) -> qdd 6x1         ABA incl. armature
//   model.txt          "nq nv" then one line per joint: "name type"
//
// Errors: one line on stderr starting with "error: ", exit status 2.

#include <pinocchio/autodiff/casadi.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/aba.hpp>

#include <casadi/casadi.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using SX = ::casadi::SX;
using ModelAD = pinocchio::ModelTpl<SX>;
using DataAD = pinocchio::DataTpl<SX>;
using VectorAD = Eigen::Matrix<SX, Eigen::Dynamic, 1>;
using MatrixAD = Eigen::Matrix<SX, Eigen::Dynamic, Eigen::Dynamic>;

[[noreturn]] void fail(const std::string& msg) {
  std::cerr << "error: " << msg << std::endl;
  std::exit(2);
}

// Symbolic column vector as both a casadi::SX and its Eigen view.
struct Sym {
  SX sx;
  VectorAD eig;
  Sym(const std::string& name, int n) : sx(SX::sym(name, n)), eig(n) {
    for (int i = 0; i < n; ++i) eig[i] = sx(i);
  }
};

template <typename Derived>
SX to_sx(const Eigen::MatrixBase<Derived>& m) {
  SX out;
  pinocchio::casadi::copy(m, out);
  return out;
}

void save(const std::string& dir, const std::string& name,
          const std::vector<SX>& in, const std::vector<std::string>& in_names,
          const std::vector<SX>& out, const std::vector<std::string>& out_names) {
  ::casadi::Function f(name, in, out, in_names, out_names);
  f.save(dir + "/" + name + ".casadi");
}

std::vector<double> parse_csv(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    double x = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0') fail("armature: not a number: '" + item + "'");
    v.push_back(x);
  }
  return v;
}

const char* joint_type(const pinocchio::Model& model, std::size_t j) {
  const std::string sn = model.joints[j].shortname();
  if (sn.find("JointModelR") == 0 && sn.find("RUB") == std::string::npos) return "revolute";
  if (sn.find("JointModelP") == 0 && sn.find("Planar") == std::string::npos) return "prismatic";
  return "unsupported";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) fail("usage: nnosc-bridge URDF TIP_FRAME OUT_DIR [ARMATURE_CSV]");
  const std::string urdf = argv[1], tip = argv[2], out = argv[3];

  pinocchio::Model model;
  try {
    pinocchio::urdf::buildModel(urdf, model);
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& c : what) if (c == '\n') c = ' ';
    fail("cannot build a model from '" + urdf + "': " + what);
  }
  if (!model.existFrame(tip)) fail("unknown tip frame '" + tip + "'");

  std::ofstream info(out + "/model.txt");
  if (!info) fail("cannot write into '" + out + "'");
  info << model.nq << " " << model.nv << "\n";
  for (std::size_t j = 1; j < model.joints.size(); ++j)
    info << model.names[j] << " " << joint_type(model, j) << "\n";
  info.close();
  for (std::size_t j = 1; j < model.joints.size(); ++j)
    if (std::string(joint_type(model, j)) == "unsupported")
      fail("joint '" + model.names[j] + "' has unsupported type " + model.joints[j].shortname());
  if (model.nq != model.nv) fail("configuration and velocity sizes differ (nq != nv)");

  if (argc == 5) {
    std::vector<double> a = parse_csv(argv[4]);
    if (static_cast<int>(a.size()) != model.nv)
      fail("armature has " + std::to_string(a.size()) + " entries, the model has " +
           std::to_string(model.nv) + " dof");
    for (int i = 0; i < model.nv; ++i) model.armature[i] = a[i];
  }

  const int n = model.nv;
  ModelAD ad = model.cast<SX>();
  DataAD data(ad);
  const auto fid = ad.getFrameId(tip);

  Sym q("q", n), qd("qd", n), tau("tau", n);

  // Tip placement and basic Jacobian, world-aligned at the tip origin.
  pinocchio::forwardKinematics(ad, data, q.eig);
  pinocchio::updateFramePlacements(ad, data);
  const auto& oMf = data.oMf[fid];
  save(out, "pose", {q.sx}, {"q"}, {to_sx(oMf.translation()), to_sx(oMf.rotation())}, {"p", "R"});

  MatrixAD J = MatrixAD::Zero(6, n);
  pinocchio::computeJointJacobians(ad, data, q.eig);
  pinocchio::getFrameJacobian(ad, data, fid, pinocchio::LOCAL_WORLD_ALIGNED, J);
  save(out, "J_basic", {q.sx}, {"q"}, {to_sx(J)}, {"J"});

  MatrixAD dJ = MatrixAD::Zero(6, n);
  pinocchio::computeJointJacobiansTimeVariation(ad, data, q.eig, qd.eig);
  pinocchio::getFrameJacobianTimeVariation(ad, data, fid, pinocchio::LOCAL_WORLD_ALIGNED, dJ);
  save(out, "Jdot_basic", {q.sx, qd.sx}, {"q", "qd"}, {to_sx(dJ)}, {"Jdot"});

  // CRBA fills the upper triangle only.
  pinocchio::crba(ad, data, q.eig);
  MatrixAD M = data.M;
  M.triangularView<Eigen::StrictlyLower>() = M.transpose().triangularView<Eigen::StrictlyLower>();
  save(out, "M", {q.sx}, {"q"}, {to_sx(M)}, {"M"});

  pinocchio::computeCoriolisMatrix(ad, data, q.eig, qd.eig);
  save(out, "C", {q.sx, qd.sx}, {"q", "qd"}, {to_sx(data.C)}, {"C"});

  pinocchio::computeGeneralizedGravity(ad, data, q.eig);
  save(out, "g", {q.sx}, {"q"}, {to_sx(data.g)}, {"g"});

  pinocchio::nonLinearEffects(ad, data, q.eig, qd.eig);
  save(out, "nle", {q.sx, qd.sx}, {"q", "qd"}, {to_sx(data.nle)}, {"nle"});

  pinocchio::aba(ad, data, q.eig, qd.eig, tau.eig);
  save(out, "aba", {q.sx, qd.sx, tau.sx}, {"q", "qd", "tau"}, {to_sx(data.ddq)}, {"qdd"});
  return 0;
}
