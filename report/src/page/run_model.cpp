#include "run_model.hpp"

#include <algorithm>

#include "mrtsltp/report/page/run_report.hpp"

namespace mrtsltp::report::detail {

RunModel::RunModel(const std::string& mjcf_path) {
  char error[1000] = "";
  model_ = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  if (model_ == nullptr) {
    // MuJoCo's message may span lines ("XML Error: ...\nElement 'x', line 3"): one line here.
    std::string why = error;
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw RunReportError(mjcf_path + ": cannot load the model named by summary.json: " + why);
  }
  for (int j = 0; j < kAxes; ++j) {
    const std::string name = "j" + std::to_string(j + 1);
    const int id = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
    if (id < 0 || model_->jnt_type[id] != mjJNT_HINGE) {
      mj_deleteModel(model_);
      throw RunReportError(mjcf_path + ": the model has no hinge joint '" + name +
                           "' (the robot's joints are j1..j6)");
    }
    qpos_adr_[j] = model_->jnt_qposadr[id];
  }
  data_ = mj_makeData(model_);
}

RunModel::~RunModel() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void RunModel::pose(const std::array<double, kAxes>& q) {
  for (int j = 0; j < kAxes; ++j) {
    data_->qpos[qpos_adr_[j]] = q[j];
  }
  // Kinematics and the camera and light frames are all a render needs; no dynamics.
  mj_kinematics(model_, data_);
  mj_camlight(model_, data_);
}

}  // namespace mrtsltp::report::detail
