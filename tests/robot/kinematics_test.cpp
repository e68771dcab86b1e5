// Forward and inverse kinematics (robot/kinematics): table 1 as data, FK against an independent
// composition of elementary transforms, IK round trips over thousands of seeded random
// configurations (of the paper's robot and of random robots of the same structure), the continuity
// chooser on continuous joint paths, singularities and the error cases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "mrtsltp/robot/kinematics.hpp"

namespace mrtsltp::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

Vector6d random_in_range(const RobotDescription& robot, std::mt19937_64& rng) {
  Vector6d q;
  for (int i = 0; i < 6; ++i) {
    std::uniform_real_distribution<double> u(rad(robot.ranges[i].min_deg),
                                             rad(robot.ranges[i].max_deg));
    q(i) = u(rng);
  }
  return q;
}

// Table 1 composed from elementary rotations and translations, independently of dh_transform.
Eigen::Isometry3d reference_fk(const RobotDescription& robot, const Vector6d& q) {
  const auto link = [](const DhRow& r, double q_rad) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(rad(r.alpha_deg), Eigen::Vector3d::UnitX())) *
           Eigen::Translation3d(r.a_mm, 0, 0) *
           Eigen::AngleAxisd(q_rad + rad(r.theta_offset_deg), Eigen::Vector3d::UnitZ()) *
           Eigen::Translation3d(0, 0, r.d_mm);
  };
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) t = t * link(robot.joints[i], q(i));
  return t * link(robot.tool, 0.0);
}

double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  // Position error in mm plus rotation error scaled by 1000 mm (a rotation error of 1e-12 at a
  // 1 m lever counts as 1e-9 mm).
  return (a.translation() - b.translation()).norm() + 1000.0 * (a.linear() - b.linear()).norm();
}

// Distance from the singular sets: |sin theta_5| (wrist), the wrist centre's distance from axis 1
// (shoulder, mm) and |sin beta| of the elbow (stretched or folded arm).
bool near_singularity(const RobotDescription& robot, const Vector6d& q) {
  const auto frames = forward_frames(robot, q);
  const Eigen::Vector3d wc = frames[3].translation();
  const double theta5 = q(4) + rad(robot.joints[4].theta_offset_deg);
  const double phi = std::atan2(robot.joints[3].d_mm, robot.joints[3].a_mm);
  const double beta = q(2) + rad(robot.joints[2].theta_offset_deg) + phi;
  return std::abs(std::sin(theta5)) < 1e-3 || wc.head<2>().norm() < 1.0 ||
         std::abs(std::sin(beta)) < 1e-3;
}

// A random robot of the structure the analytic IK solves, with every free parameter used.
RobotDescription random_robot(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> len(50.0, 600.0);
  std::uniform_real_distribution<double> off(-100.0, 100.0);
  std::uniform_real_distribution<double> ang(-180.0, 180.0);
  std::uniform_real_distribution<double> lo(-180.0, -60.0);
  std::uniform_real_distribution<double> hi(60.0, 180.0);
  RobotDescription r = paper_robot();
  r.name = "random";
  r.joints[0].d_mm = len(rng);
  r.joints[1].a_mm = off(rng);
  r.joints[1].d_mm = off(rng);  // shoulder offset d_2 + d_3
  r.joints[2].a_mm = (rng() % 2 ? 1.0 : -1.0) * len(rng);
  r.joints[2].d_mm = off(rng);
  r.joints[3].a_mm = off(rng);
  r.joints[3].d_mm = len(rng);
  r.joints[5].d_mm = off(rng);
  for (int i = 0; i < 6; ++i) {
    r.joints[i].theta_offset_deg = ang(rng);
    r.ranges[i] = {lo(rng), hi(rng)};
  }
  r.ranges[5] = {-360.0, 360.0};
  r.tool = {off(rng), ang(rng), ang(rng), len(rng)};  // a general fixed tool transform
  return r;
}

TEST(Kinematics, PaperRobotIsTable1) {
  const RobotDescription& r = paper_robot();
  const double a[6] = {0, 85, 380, 85, 0, 0};
  const double alpha[6] = {0, -90, 0, -90, 90, -90};
  const double offset[6] = {0, -90, 0, 0, 0, 0};
  const double d[6] = {0, 0, 0, 425, 0, 0};
  const double lo[6] = {-170, -92, -129, -160, -120, -360};
  const double hi[6] = {170, 135, 116, 160, 120, 360};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r.joints[i].a_mm, a[i]) << i;
    EXPECT_EQ(r.joints[i].alpha_deg, alpha[i]) << i;
    EXPECT_EQ(r.joints[i].theta_offset_deg, offset[i]) << i;
    EXPECT_EQ(r.joints[i].d_mm, d[i]) << i;
    EXPECT_EQ(r.ranges[i].min_deg, lo[i]) << i;
    EXPECT_EQ(r.ranges[i].max_deg, hi[i]) << i;
  }
  EXPECT_EQ(r.tool.d_mm, 85.0);
  EXPECT_EQ(r.tool.a_mm, 0.0);
  EXPECT_NO_THROW(check_solvable(r));
}

TEST(Kinematics, HomePoseByHand) {
  // q = 0: theta_2 = -90 deg raises the upper arm (380 mm) from the shoulder (85 mm out), the
  // forearm (85 mm up, 425 mm out) is horizontal, the tool (85 mm) points along x_0.
  Eigen::Matrix4d expected;
  expected << 0, 0, 1, 595,  //
      0, -1, 0, 0,           //
      1, 0, 0, 465,          //
      0, 0, 0, 1;
  EXPECT_LT((forward_kinematics(paper_robot(), Vector6d::Zero()).matrix() - expected).norm(),
            1e-12);
}

TEST(Kinematics, ForwardMatchesElementaryTransforms) {
  std::mt19937_64 rng(1);
  for (int n = 0; n < 2000; ++n) {
    const RobotDescription robot = n % 2 ? paper_robot() : random_robot(rng);
    const Vector6d q = random_in_range(robot, rng);
    ASSERT_LT(pose_error(forward_kinematics(robot, q), reference_fk(robot, q)), 1e-9)
        << q.transpose();
  }
}

TEST(Kinematics, InverseRoundTripOnRandomConfigurations) {
  std::mt19937_64 rng(42);
  const RobotDescription& robot = paper_robot();
  int checked_membership = 0;
  std::size_t most = 0;
  for (int n = 0; n < 5000; ++n) {
    const Vector6d q = random_in_range(robot, rng);
    const Eigen::Isometry3d pose = forward_kinematics(robot, q);
    const std::vector<Vector6d> solutions = inverse_kinematics(robot, pose, q);
    ASSERT_FALSE(solutions.empty());
    most = std::max(most, solutions.size());
    double nearest = 1e9;
    for (std::size_t i = 0; i < solutions.size(); ++i) {
      ASSERT_TRUE(in_range(robot, solutions[i])) << solutions[i].transpose();
      ASSERT_LT(pose_error(forward_kinematics(robot, solutions[i]), pose), 1e-8)
          << "q = " << q.transpose() << " solution " << solutions[i].transpose();
      nearest = std::min(nearest, (solutions[i] - q).cwiseAbs().maxCoeff());
      for (std::size_t j = 0; j < i; ++j) {
        ASSERT_GT((solutions[i] - solutions[j]).cwiseAbs().maxCoeff(), 1e-9)
            << "duplicate solution";
      }
    }
    if (!near_singularity(robot, q)) {
      ++checked_membership;
      ASSERT_LT(nearest, 1e-7) << "the original configuration is missing: " << q.transpose();
    }
  }
  EXPECT_GT(checked_membership, 4900);
  EXPECT_LE(most, 16u);  // 2 shoulder x 2 elbow x 2 wrist, x 2 for q6 +- 2 pi
  EXPECT_GE(most, 4u);
}

TEST(Kinematics, Joint6RangeGivesBothTurns) {
  // Table 1 allows q6 in [-360, 360] deg: every pose with an in-range solution has the same
  // configuration with q6 - 2 pi or q6 + 2 pi too.
  std::mt19937_64 rng(7);
  for (int n = 0; n < 1000; ++n) {
    Vector6d q = random_in_range(paper_robot(), rng);
    const auto solutions =
        inverse_kinematics(paper_robot(), forward_kinematics(paper_robot(), q), q);
    for (const Vector6d& s : solutions) {
      Vector6d other = s;
      other(5) += s(5) > 0 ? -2 * kPi : 2 * kPi;
      const bool found = std::any_of(solutions.begin(), solutions.end(), [&](const Vector6d& t) {
        return (t - other).cwiseAbs().maxCoeff() < 1e-9;
      });
      ASSERT_TRUE(found) << s.transpose();
    }
  }
}

TEST(Kinematics, InverseRoundTripOnRandomRobotsOfTheSameStructure) {
  std::mt19937_64 rng(2024);
  int checked_membership = 0;
  for (int n = 0; n < 3000; ++n) {
    const RobotDescription robot = random_robot(rng);
    const Vector6d q = random_in_range(robot, rng);
    const Eigen::Isometry3d pose = forward_kinematics(robot, q);
    const auto solutions = inverse_kinematics(robot, pose, q);
    double nearest = 1e9;
    for (const Vector6d& s : solutions) {
      ASSERT_TRUE(in_range(robot, s));
      ASSERT_LT(pose_error(forward_kinematics(robot, s), pose), 1e-7)
          << "robot " << n << " " << s.transpose();
      nearest = std::min(nearest, (s - q).cwiseAbs().maxCoeff());
    }
    if (!near_singularity(robot, q)) {
      ++checked_membership;
      ASSERT_LT(nearest, 1e-6) << "robot " << n << ": original missing " << q.transpose();
    }
  }
  EXPECT_GT(checked_membership, 2800);
}

TEST(Kinematics, WristSingularityKeepsTheHintedQ4) {
  std::mt19937_64 rng(3);
  for (int n = 0; n < 500; ++n) {
    Vector6d q = random_in_range(paper_robot(), rng);
    q(4) = 0.0;  // axes 4 and 6 aligned
    const Eigen::Isometry3d pose = forward_kinematics(paper_robot(), q);
    const auto solutions = inverse_kinematics(paper_robot(), pose, q);
    const Vector6d& best = nearest_solution(solutions, q);
    EXPECT_LT((best - q).cwiseAbs().maxCoeff(), 1e-7) << q.transpose();
    for (const Vector6d& s : solutions)
      ASSERT_LT(pose_error(forward_kinematics(paper_robot(), s), pose), 1e-8);
  }
}

TEST(Kinematics, ShoulderSingularityKeepsTheHintedQ1) {
  // Wrist centre on the axis of joint 1: q1 is free and the hint fixes it. With q2 = -0.5 rad, the
  // q3 that puts the wrist centre on the axis lies in [-1.5, 0] rad (found by bisection).
  const RobotDescription& robot = paper_robot();
  Vector6d q;
  q << 0.4, -0.5, 0.0, 0.3, 0.7, -1.0;
  const auto radial = [&](double q3) {
    Vector6d t = q;
    t(2) = q3;
    return forward_frames(robot, t)[3].translation().head<2>().dot(
        Eigen::Vector2d(std::cos(0.4), std::sin(0.4)));
  };
  double lo = -1.5;
  double hi = 0.0;
  ASSERT_LT(radial(lo) * radial(hi), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (radial(lo) * radial(mid) <= 0.0 ? hi : lo) = mid;
  }
  q(2) = 0.5 * (lo + hi);
  ASSERT_LT(forward_frames(robot, q)[3].translation().head<2>().norm(), 1e-9);
  const Eigen::Isometry3d pose = forward_kinematics(robot, q);
  const auto solutions = inverse_kinematics(robot, pose, q);
  EXPECT_LT((nearest_solution(solutions, q) - q).cwiseAbs().maxCoeff(), 1e-6);
  for (const Vector6d& s : solutions)
    EXPECT_LT(pose_error(forward_kinematics(robot, s), pose), 1e-7);
}

TEST(Kinematics, NoSolutionIsEverOutOfRangeAndRangeFailuresSaySo) {
  // Configurations drawn from twice the ranges: where IK answers, every answer is in range and
  // reproduces the pose; where it throws, the pose was reachable, so the reason is the ranges.
  std::mt19937_64 rng(11);
  const RobotDescription& robot = paper_robot();
  int range_failures = 0;
  for (int n = 0; n < 3000; ++n) {
    Vector6d q = 2.0 * random_in_range(robot, rng);
    const Eigen::Isometry3d pose = forward_kinematics(robot, q);
    try {
      for (const Vector6d& s : inverse_kinematics(robot, pose)) {
        ASSERT_TRUE(in_range(robot, s));
        ASSERT_LT(pose_error(forward_kinematics(robot, s), pose), 1e-8);
      }
    } catch (const KinematicsError& e) {
      ++range_failures;
      const std::string what = e.what();
      ASSERT_NE(what.find("violates a joint range"), std::string::npos) << what;
      ASSERT_NE(what.find("outside"), std::string::npos) << what;
      ASSERT_NE(what.find("p = ["), std::string::npos) << what;
    }
  }
  EXPECT_GT(range_failures, 10);
}

TEST(Kinematics, ErrorsNameThePoseAndTheReason) {
  const RobotDescription& robot = paper_robot();
  const auto message = [&](const Eigen::Isometry3d& pose) {
    try {
      inverse_kinematics(robot, pose);
    } catch (const KinematicsError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 1500.0, -200.0, 100.0;
  const std::string unreachable = message(far);
  EXPECT_NE(unreachable.find("out of reach"), std::string::npos) << unreachable;
  EXPECT_NE(unreachable.find("p = [1500, -200, 100] mm"), std::string::npos) << unreachable;

  Eigen::Isometry3d bad = forward_kinematics(robot, Vector6d::Constant(0.2));
  bad(1, 2) = std::nan("");
  EXPECT_NE(message(bad).find("non-finite"), std::string::npos) << message(bad);

  Eigen::Isometry3d skew = forward_kinematics(robot, Vector6d::Constant(0.2));
  skew.linear() *= 1.01;
  EXPECT_NE(message(skew).find("orthonormal"), std::string::npos) << message(skew);

  Eigen::Isometry3d mirrored = forward_kinematics(robot, Vector6d::Constant(0.2));
  mirrored.linear().col(0) *= -1.0;
  EXPECT_NE(message(mirrored).find("orthonormal"), std::string::npos) << message(mirrored);

  EXPECT_THROW(forward_kinematics(robot, Vector6d::Constant(std::nan(""))), KinematicsError);
  Vector6d out = Vector6d::Zero();
  out(2) = rad(120.0);
  try {
    check_in_range(robot, out);
    ADD_FAILURE() << "q3 = 120 deg accepted";
  } catch (const KinematicsError& e) {
    EXPECT_NE(std::string(e.what()).find("q3"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_in_range(robot, Vector6d::Zero()));

  RobotDescription other = robot;
  other.joints[4].alpha_deg = -90.0;
  EXPECT_THROW(inverse_kinematics(other, far), std::invalid_argument);
  EXPECT_THROW(nearest_solution({}, Vector6d::Zero()), std::invalid_argument);
}

TEST(Kinematics, NearestRotationProjectsRoundedMatrices) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> noise(-5e-4, 5e-4);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Matrix3d r = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    Eigen::Matrix3d rounded = r;
    for (int i = 0; i < 9; ++i) rounded.data()[i] += noise(rng);
    const Eigen::Matrix3d p = nearest_rotation(rounded);
    ASSERT_LT((p.transpose() * p - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    ASSERT_NEAR(p.determinant(), 1.0, 1e-12);
    ASSERT_LT((p - r).norm(), 3e-3);
    ASSERT_LE((p - rounded).norm(), (r - rounded).norm() + 1e-12);  // nearest, so no farther than r
  }
  EXPECT_THROW(nearest_rotation(-Eigen::Matrix3d::Identity()), KinematicsError);
}

// A smooth in-range joint path q(t) = centre + amplitude sin(w t + phase) that keeps clear of the
// singularities, where IK branches meet and "nearest" may legitimately hop between them.
std::vector<Vector6d> smooth_joint_path(std::mt19937_64& rng, int samples) {
  const RobotDescription& robot = paper_robot();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (true) {
    Vector6d centre, amplitude, w, phase;
    for (int i = 0; i < 6; ++i) {
      const double lo = rad(robot.ranges[i].min_deg);
      const double hi = rad(robot.ranges[i].max_deg);
      amplitude(i) = 0.3 * (hi - lo) * u(rng) / 2.0;
      centre(i) = lo + amplitude(i) + (hi - lo - 2.0 * amplitude(i)) * u(rng);
      w(i) = 1.0 + 3.0 * u(rng);
      phase(i) = 2.0 * kPi * u(rng);
    }
    std::vector<Vector6d> path;
    bool clear = true;
    for (int k = 0; k < samples && clear; ++k) {
      const double t = 2.0 * k / samples;
      path.push_back(centre + amplitude.cwiseProduct((w * t + phase).array().sin().matrix()));
      const Vector6d& q = path.back();
      const double beta = q(2) + std::atan2(425.0, 85.0);  // elbow angle, 0 when stretched
      clear = std::abs(std::sin(q(4))) > 0.05 && std::abs(std::sin(beta)) > 0.05 &&
              forward_frames(robot, q)[3].translation().head<2>().norm() > 20.0;
    }
    if (clear) return path;
  }
}

TEST(Kinematics, ChooserFollowsContinuousPathsWithoutBranchJumps) {
  std::mt19937_64 rng(99);
  const RobotDescription& robot = paper_robot();
  for (int n = 0; n < 60; ++n) {
    const std::vector<Vector6d> path = smooth_joint_path(rng, 400);
    Vector6d q = path[0];
    for (std::size_t k = 1; k < path.size(); ++k) {
      q = solve_continuous(robot, forward_kinematics(robot, path[k]), q, 0.35);
      ASSERT_LT((q - path[k]).cwiseAbs().maxCoeff(), 1e-7) << "path " << n << " sample " << k;
    }
  }
}

TEST(Kinematics, ChooserPassesTheWristSingularityContinuously) {
  // q5 crosses 0 through exact zeros; nearest-solution tracking stays on the original path.
  const RobotDescription& robot = paper_robot();
  Vector6d q;
  q << 0.5, 0.3, 0.2, 0.4, 0.3, -0.5;
  Vector6d tracked = q;
  for (int k = 1; k <= 60; ++k) {
    Vector6d target = q;
    target(4) = 0.3 - 0.01 * k;  // 0.3 ... -0.3, exactly 0 at k = 30
    target(3) = 0.4 + 0.002 * k;
    target(5) = -0.5 + 0.003 * k;
    tracked = solve_continuous(robot, forward_kinematics(robot, target), tracked, 0.35);
    EXPECT_LT(pose_error(forward_kinematics(robot, tracked), forward_kinematics(robot, target)),
              1e-8);
    if (k != 30) {
      EXPECT_LT((tracked - target).cwiseAbs().maxCoeff(), 1e-6) << k;
    }
  }
}

TEST(Kinematics, ChooserReportsTheEndOfABranch) {
  // q4 runs into its 160 deg limit; the only solutions left are the flipped wrist, a jump of pi.
  const RobotDescription& robot = paper_robot();
  Vector6d q;
  q << 0.3, 0.4, 0.3, rad(150.0), 0.8, 0.2;
  Vector6d tracked = q;
  bool reported = false;
  for (int k = 1; k <= 40 && !reported; ++k) {
    Vector6d target = q;
    target(3) = rad(150.0 + 0.5 * k);
    try {
      tracked = solve_continuous(robot, forward_kinematics(robot, target), tracked, 0.35);
      ASSERT_LE(target(3), rad(160.0) + 1e-12) << "followed q4 past its range";
    } catch (const KinematicsError& e) {
      reported = true;
      EXPECT_GT(target(3), rad(160.0));
      EXPECT_NE(std::string(e.what()).find("branch"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(reported);
}

}  // namespace
}  // namespace mrtsltp::robot
