#pragma once
// A Kalman filter on the ball with a uniformly accelerated model, as the goalkeeper's Hold
// behaviour of Inha-United uses (docs/positioning.md). State (x, y, vx, vy, ax, ay) in the field
// frame; the measurement is the ball's field position when the robot sees it. Fixed-size Eigen
// matrices only: no allocation, ever.
#include <libero/types.hpp>

#include <Eigen/Core>

namespace libero::positioning {

class BallFilter {
 public:
  struct Settings {
    double measurementStd = 0.05;  // m, std dev of one position measurement
    double jerkNoise = 0.3;        // m/s^3, spectral density of the white-jerk process noise
    // A measurement whose normalised innovation squared exceeds this (chi², 2 dof) means the
    // motion changed (a kick, a contact): the velocity and acceleration are opened up again.
    double manoeuvreGate = 16.0;
    double resetDistance = 1.0;  // m, a measurement this far from the prediction restarts it
  };
  using State = Eigen::Matrix<double, 6, 1>;
  using Covariance = Eigen::Matrix<double, 6, 6>;

  BallFilter() = default;
  explicit BallFilter(const Settings& settings) : settings_(settings) {}

  void setSettings(const Settings& s) { settings_ = s; }
  const Settings& settings() const { return settings_; }

  // One cycle: advance to `time` (seconds of the platform clock), then correct with the
  // measurement if the ball was seen. Before the first sighting nothing happens.
  void update(double time, bool seen, const Vec2& measurement);
  void reset() { initialized_ = false; }

  bool initialized() const { return initialized_; }
  double time() const { return time_; }
  Vec2 position() const { return {x_(0), x_(1)}; }
  Vec2 velocity() const { return {x_(2), x_(3)}; }
  Vec2 acceleration() const { return {x_(4), x_(5)}; }
  const Covariance& covariance() const { return p_; }

  // Where the ball will be `seconds` after the filter's time. The model's acceleration is
  // applied until the velocity would turn back against itself: friction stops a ball, it never
  // rolls it back, so the prediction is clamped at the stop time -(v·a)/|a|^2.
  Vec2 predict(double seconds) const;
  // The time until the ball stops under the model (infinity if it does not decelerate).
  double timeToStop() const;

 private:
  void start(double time, const Vec2& z);
  void advance(double dt);

  Settings settings_;
  bool initialized_ = false;
  double time_ = 0;
  State x_ = State::Zero();
  Covariance p_ = Covariance::Identity();
};

}  // namespace libero::positioning
