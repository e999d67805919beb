#include "ball_filter.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libero::positioning {

namespace {
constexpr double kInitialVelocityVar = 1.0;      // (m/s)^2: a first sighting says nothing of speed
constexpr double kInitialAccelerationVar = 1.0;  // (m/s^2)^2
}  // namespace

void BallFilter::start(double time, const Vec2& z) {
  initialized_ = true;
  time_ = time;
  x_ = State::Zero();
  x_(0) = z.x();
  x_(1) = z.y();
  const double r = settings_.measurementStd * settings_.measurementStd;
  p_ = Covariance::Zero();
  p_.diagonal() << r, r, kInitialVelocityVar, kInitialVelocityVar, kInitialAccelerationVar,
      kInitialAccelerationVar;
}

void BallFilter::advance(double dt) {
  if (dt <= 0) return;
  // Per axis: p' = p + v dt + a dt^2/2, v' = v + a dt, a' = a.
  Eigen::Matrix3d f;
  f << 1, dt, 0.5 * dt * dt, 0, 1, dt, 0, 0, 1;
  // Discrete white-jerk noise (per axis), scaled by the spectral density q.
  const double q = settings_.jerkNoise * settings_.jerkNoise;
  const double t2 = dt * dt, t3 = t2 * dt, t4 = t3 * dt, t5 = t4 * dt;
  Eigen::Matrix3d qa;
  qa << t5 / 20, t4 / 8, t3 / 6, t4 / 8, t3 / 3, t2 / 2, t3 / 6, t2 / 2, dt;
  qa *= q;
  // The state is ordered (x, y, vx, vy, ax, ay): axis k uses rows k, k+2, k+4.
  Covariance bigF = Covariance::Zero(), bigQ = Covariance::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) {
        bigF(2 * i + k, 2 * j + k) = f(i, j);
        bigQ(2 * i + k, 2 * j + k) = qa(i, j);
      }
  x_ = bigF * x_;
  p_ = bigF * p_ * bigF.transpose() + bigQ;
}

void BallFilter::update(double time, bool seen, const Vec2& z) {
  if (!initialized_) {
    if (seen) start(time, z);
    return;
  }
  advance(time - time_);
  time_ = std::max(time_, time);
  if (!seen) return;
  const Vec2 innovation = z - position();
  if (innovation.norm() > settings_.resetDistance) {  // the ball was moved, not rolled
    start(time, z);
    return;
  }
  // H picks the position: S = P[0:2,0:2] + R, K = P[:,0:2] S^-1.
  const double r = settings_.measurementStd * settings_.measurementStd;
  Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
  if (innovation.dot(s.inverse() * innovation) > settings_.manoeuvreGate) {
    // The low process noise that makes a rolling ball's deceleration precise would make the
    // filter follow a kick slowly: forget what it knew of the motion instead.
    p_.block<2, 2>(2, 2) += kInitialVelocityVar * Eigen::Matrix2d::Identity();
    p_.block<2, 2>(4, 4) += kInitialAccelerationVar * Eigen::Matrix2d::Identity();
    s = p_.topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
  }
  const Eigen::Matrix<double, 6, 2> k = p_.leftCols<2>() * s.inverse();
  x_ += k * innovation;
  p_ -= k * p_.topRows<2>();
  p_ = 0.5 * (p_ + p_.transpose());  // keep it symmetric against rounding
}

double BallFilter::timeToStop() const {
  const Vec2 v = velocity(), a = acceleration();
  const double va = v.dot(a), aa = a.squaredNorm();
  if (va >= 0 || aa <= 1e-12) return std::numeric_limits<double>::infinity();
  return -va / aa;
}

Vec2 BallFilter::predict(double seconds) const {
  const double t = std::clamp(seconds, 0.0, timeToStop());
  return position() + velocity() * t + 0.5 * acceleration() * t * t;
}

}  // namespace libero::positioning
