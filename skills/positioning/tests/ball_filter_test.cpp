// BallFilter: Kalman filter with a uniformly accelerated model.
#include <catch2/catch.hpp>

#include "ball_filter.hpp"

#include <cmath>
#include <random>

using libero::Vec2;
using libero::positioning::BallFilter;

namespace {

// A ball rolling with constant friction deceleration `a` from `v0` along `dir`; measured at
// 30 Hz with Gaussian noise. Returns the filter after `observeFor` seconds.
struct RollingBall {
  Vec2 start{-1.0, 0.5}, dir = Vec2(std::cos(0.5), std::sin(0.5));
  double v0 = 1.5, a = 0.4;
  double stopTime() const { return v0 / a; }
  Vec2 at(double t) const {
    const double tt = std::min(t, stopTime());
    return start + dir * (v0 * tt - 0.5 * a * tt * tt);
  }
  Vec2 stopPoint() const { return at(stopTime()); }
};

BallFilter observe(const RollingBall& ball, double observeFor, double noise, unsigned seed) {
  BallFilter f;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  for (int k = 0; k * (1.0 / 30) <= observeFor + 1e-9; ++k) {
    const double t = k / 30.0;
    f.update(t, true, ball.at(t) + Vec2(n(rng), n(rng)));
  }
  return f;
}

}  // namespace

TEST_CASE("BallFilter: nothing is known before the first sighting", "[positioning][filter]") {
  BallFilter f;
  f.update(0.0, false, Vec2(1, 1));
  CHECK_FALSE(f.initialized());
  f.update(0.1, true, Vec2(1, 1));
  CHECK(f.initialized());
  CHECK(f.position().isApprox(Vec2(1, 1)));
}

TEST_CASE("BallFilter: a ball lying still is predicted where it lies", "[positioning][filter]") {
  BallFilter f;
  for (int k = 0; k < 60; ++k) f.update(k / 30.0, true, Vec2(2.0, -1.0));
  CHECK((f.predict(3.0) - Vec2(2.0, -1.0)).norm() < 0.01);
}

TEST_CASE("BallFilter: the stop point of a ball rolling with friction is predicted",
          "[positioning][filter]") {
  const RollingBall ball;  // stops after 3.75 s and 2.81 m
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const BallFilter f = observe(ball, 2.0, 0.02, seed);  // it has rolled 2.2 m of 2.8 m
    const Vec2 predictedStop = f.predict(10.0);  // long after it stopped: clamped at the stop
    INFO("seed " << seed << " predicted " << predictedStop.transpose() << " true "
                 << ball.stopPoint().transpose());
    CHECK((predictedStop - ball.stopPoint()).norm() < 0.3);
    // And the position half a second ahead, while it still rolls.
    CHECK((f.predict(0.5) - ball.at(2.5)).norm() < 0.1);
  }
}

TEST_CASE("BallFilter: a kicked ball is followed within a few frames", "[positioning][filter]") {
  BallFilter f;
  const Vec2 dir(0.6, 0.8);
  auto at = [&](double t) {  // lies still for 1 s, then kicked at 1.5 m/s, friction 0.4 m/s^2
    const double tt = std::max(0.0, t - 1.0);
    return Vec2(dir * (1.5 * tt - 0.2 * tt * tt));
  };
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.02);
  for (int k = 0; k <= 39; ++k) f.update(k / 30.0, true, at(k / 30.0) + Vec2(n(rng), n(rng)));
  // 0.3 s after the kick, half a second ahead (what the goalkeeper asks for).
  CHECK((f.predict(0.5) - at(1.3 + 0.5)).norm() < 0.2);
}

TEST_CASE("BallFilter: the prediction never rolls the ball back", "[positioning][filter]") {
  const RollingBall ball;
  const BallFilter f = observe(ball, 1.0, 0.0, 1);
  CHECK(std::isfinite(f.timeToStop()));
  CHECK((f.predict(100.0) - f.predict(f.timeToStop())).norm() < 1e-9);
}

TEST_CASE("BallFilter: a ball moved far away restarts the filter", "[positioning][filter]") {
  BallFilter f;
  for (int k = 0; k < 30; ++k) f.update(k / 30.0, true, Vec2(0.0, 0.0));
  f.update(1.0, true, Vec2(3.0, 2.0));  // placed elsewhere by a referee
  CHECK(f.position().isApprox(Vec2(3.0, 2.0)));
  CHECK(f.velocity().norm() == 0.0);
}
