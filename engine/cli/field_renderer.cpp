#include "field_renderer.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace libero::cli {

namespace {
const cv::Scalar kGrass(58, 125, 46), kGrassDark(52, 114, 41), kLine(235, 235, 235);
const cv::Scalar kTeam[2] = {cv::Scalar(219, 130, 35), cv::Scalar(40, 60, 220)};  // BGR: blue, red
const cv::Scalar kBall(0, 140, 255);
constexpr int kGridPerMetre = 4;
constexpr std::size_t kTrackLength = 60;  // two seconds at 30 Hz
}  // namespace

FieldRenderer::FieldRenderer(int widthPx) : width_(widthPx) {
  margin_ = widthPx / 20;
  height_ = static_cast<int>(widthPx * 0.72);
}

cv::Point FieldRenderer::View::px(double x, double y) const {
  return {static_cast<int>(std::lround(centre.x + x * scale)),
          static_cast<int>(std::lround(centre.y - y * scale))};
}

void FieldRenderer::drawField(cv::Mat& img, const FieldView& v, const View& at) const {
  auto px = [&](double x, double y) { return at.px(x, y); };
  const double scale_ = at.scale;
  img.setTo(kGrassDark);
  const double L = v.fieldLength, W = v.fieldWidth;
  // Mowing stripes, as on a real pitch, so motion is easy to follow.
  for (int i = 0; i < 9; ++i) {
    double x0 = -L / 2 + i * L / 9;
    if (i % 2 == 0)
      cv::rectangle(img, px(x0, W / 2 + 0.4), px(x0 + L / 9, -W / 2 - 0.4), kGrass, cv::FILLED);
  }
  const int t = std::max(2, width_ / 400);
  cv::rectangle(img, px(-L / 2, W / 2), px(L / 2, -W / 2), kLine, t, cv::LINE_AA);
  cv::line(img, px(0, W / 2), px(0, -W / 2), kLine, t, cv::LINE_AA);
  cv::circle(img, px(0, 0), static_cast<int>(v.centreCircleRadius * scale_), kLine, t, cv::LINE_AA);
  cv::circle(img, px(0, 0), t + 1, kLine, cv::FILLED, cv::LINE_AA);
  for (int side : {-1, 1}) {
    double gx = side * L / 2;
    cv::rectangle(img, px(gx, v.penaltyAreaWidth / 2),
                  px(gx - side * v.penaltyAreaLength, -v.penaltyAreaWidth / 2), kLine, t,
                  cv::LINE_AA);
    // Goal: posts and net behind the line, in the colour of the team defending it.
    cv::Scalar owner = kTeam[side < 0 ? 0 : 1];
    cv::rectangle(img, px(gx, v.goalWidth / 2), px(gx + side * 0.35, -v.goalWidth / 2), owner * 0.6,
                  cv::FILLED);
    cv::rectangle(img, px(gx, v.goalWidth / 2), px(gx + side * 0.35, -v.goalWidth / 2), kLine, t,
                  cv::LINE_AA);
  }
}

void FieldRenderer::drawRobots(cv::Mat& img, const FieldView& v,
                               const std::vector<RobotLabel>& labels) const {
  const int r = static_cast<int>(0.16 * scale_);
  for (const auto& rb : v.robots) {
    if (rb.penalized) continue;
    cv::Point c = px(rb.pose.x, rb.pose.y);
    cv::Scalar col = kTeam[rb.team & 1];
    if (rb.fallen) col = col * 0.5;
    cv::circle(img, c + cv::Point(2, 3), r, cv::Scalar(20, 40, 20), cv::FILLED,
               cv::LINE_AA);  // shadow
    cv::circle(img, c, r, col, cv::FILLED, cv::LINE_AA);
    cv::circle(img, c, r, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    cv::Point head(c.x + static_cast<int>(std::cos(rb.pose.theta) * r * 1.5),
                   c.y - static_cast<int>(std::sin(rb.pose.theta) * r * 1.5));
    cv::line(img, c, head, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    std::string letter = std::to_string(rb.number);
    std::string activity;
    for (const auto& l : labels)
      if (l.team == rb.team && l.number == rb.number) {
        if (!l.role.empty()) letter = l.role.substr(0, 1);
        activity = l.activity;
      }
    const double fs = scale_ / 160.0;
    int base = 0;
    cv::Size ts = cv::getTextSize(letter, cv::FONT_HERSHEY_DUPLEX, fs, 1, &base);
    cv::putText(img, letter, c + cv::Point(-ts.width / 2, ts.height / 2), cv::FONT_HERSHEY_DUPLEX,
                fs, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    if (rb.fallen) activity = "fallen";
    if (!activity.empty())
      cv::putText(img, activity, c + cv::Point(r + 3, -r), cv::FONT_HERSHEY_SIMPLEX, fs * 0.55,
                  cv::Scalar(240, 240, 240), 1, cv::LINE_AA);
  }
  // Penalized robots wait beside the field, greyed out.
  int slot[2] = {0, 0};
  for (const auto& rb : v.robots) {
    if (!rb.penalized) continue;
    int k = slot[rb.team & 1]++;
    cv::Point c = px((rb.team == 0 ? -1 : 1) * (0.6 + 0.45 * k), -v.fieldWidth / 2 - 0.35);
    cv::circle(img, c, r, kTeam[rb.team & 1] * 0.4, cv::FILLED, cv::LINE_AA);
    cv::putText(img, "P", c + cv::Point(-r / 2, r / 2), cv::FONT_HERSHEY_DUPLEX, scale_ / 200.0,
                cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
  }
}

void FieldRenderer::drawBanner(cv::Mat& img, const FieldView& v, const std::string& t0,
                               const std::string& t1) const {
  cv::rectangle(img, {0, 0}, {width_, 36}, cv::Scalar(30, 30, 30), cv::FILLED);
  char clock[64];
  int secs = static_cast<int>(std::max(0.0, v.timeLeft));
  std::snprintf(clock, sizeof clock, "%d  :  %d", v.score[0], v.score[1]);
  cv::Size s = cv::getTextSize(clock, cv::FONT_HERSHEY_DUPLEX, 0.9, 2, nullptr);
  cv::putText(img, clock, {width_ / 2 - s.width / 2, 27}, cv::FONT_HERSHEY_DUPLEX, 0.9,
              cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  cv::putText(img, t0, {margin_, 26}, cv::FONT_HERSHEY_DUPLEX, 0.7, kTeam[0] * 1.2, 1, cv::LINE_AA);
  cv::Size s1 = cv::getTextSize(t1, cv::FONT_HERSHEY_DUPLEX, 0.7, 1, nullptr);
  cv::putText(img, t1, {width_ - margin_ - s1.width, 26}, cv::FONT_HERSHEY_DUPLEX, 0.7,
              kTeam[1] * 1.2, 1, cv::LINE_AA);
  char info[96];
  std::snprintf(info, sizeof info, "half %d  %02d:%02d  %s", v.half, secs / 60, secs % 60,
                std::string(toString(v.gameState)).c_str());
  cv::putText(img, info, {margin_, height_ - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
}

const cv::Mat& FieldRenderer::frame(const FieldView& v, const std::vector<RobotLabel>& labels,
                                    const std::string& t0, const std::string& t1) {
  scale_ = std::min((width_ - 2.0 * margin_) / (v.fieldLength + 0.8),
                    (height_ - 60.0) / (v.fieldWidth + 1.0));
  main_ = {scale_, {width_ / 2.0, height_ / 2.0 + 18}};
  if (frame_.empty()) frame_.create(height_, width_, CV_8UC3);
  names_[0] = t0;
  names_[1] = t1;
  drawField(frame_, v, main_);
  ballTrack_.push_back({v.ball.x(), v.ball.y()});
  if (ballTrack_.size() > kTrackLength) ballTrack_.pop_front();
  for (std::size_t i = 1; i < ballTrack_.size(); ++i) {
    double a = static_cast<double>(i) / ballTrack_.size();
    cv::line(frame_, px(ballTrack_[i - 1].x, ballTrack_[i - 1].y),
             px(ballTrack_[i].x, ballTrack_[i].y), kBall * a + kGrass * (1 - a), 2, cv::LINE_AA);
  }
  drawRobots(frame_, v, labels);
  cv::circle(frame_, px(v.ball.x(), v.ball.y()), std::max(4, static_cast<int>(0.06 * scale_)),
             kBall, cv::FILLED, cv::LINE_AA);
  cv::circle(frame_, px(v.ball.x(), v.ball.y()), std::max(4, static_cast<int>(0.06 * scale_)),
             cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  drawBanner(frame_, v, t0, t1);
  // Heat maps count where robots stood while the ball was in play.
  if (v.gameState == GameState::Playing) {
    const int gw = static_cast<int>(v.fieldLength * kGridPerMetre),
              gh = static_cast<int>(v.fieldWidth * kGridPerMetre);
    if (heat_.empty()) heat_ = {cv::Mat::zeros(gh, gw, CV_32F), cv::Mat::zeros(gh, gw, CV_32F)};
    for (const auto& rb : v.robots) {
      if (rb.penalized) continue;
      int gx =
          std::clamp(static_cast<int>((rb.pose.x + v.fieldLength / 2) * kGridPerMetre), 0, gw - 1);
      int gy =
          std::clamp(static_cast<int>((v.fieldWidth / 2 - rb.pose.y) * kGridPerMetre), 0, gh - 1);
      heat_[rb.team & 1].at<float>(gy, gx) += 1.f;
    }
  }
  last_ = v;
  return frame_;
}

cv::Mat FieldRenderer::heatmap(int team) const {
  // A half-size field tinted with the team's occupancy.
  cv::Mat img(height_ / 2, width_ / 2, CV_8UC3);
  const FieldView& v = last_;
  const View at{scale_ / 2, {img.cols / 2.0, (img.rows - 20) / 2.0}};
  drawField(img, v, at);
  if (!heat_.empty()) {
    cv::Mat blurred;
    cv::GaussianBlur(heat_[team], blurred, cv::Size(0, 0), 1.2);
    double mx = 0;
    cv::minMaxLoc(blurred, nullptr, &mx);
    if (mx > 0) blurred /= mx;
    for (int gy = 0; gy < blurred.rows; ++gy)
      for (int gx = 0; gx < blurred.cols; ++gx) {
        float a = blurred.at<float>(gy, gx);
        if (a < 0.03f) continue;
        double x0 = gx / static_cast<double>(kGridPerMetre) - v.fieldLength / 2;
        double y0 = v.fieldWidth / 2 - gy / static_cast<double>(kGridPerMetre);
        cv::Rect cell(at.px(x0, y0), at.px(x0 + 1.0 / kGridPerMetre, y0 - 1.0 / kGridPerMetre));
        cv::Mat roi = img(cell & cv::Rect(0, 0, img.cols, img.rows));
        cv::Mat tint(roi.size(), CV_8UC3, kTeam[team]);
        cv::addWeighted(roi, 1.0 - 0.85 * a, tint, 0.85 * a, 0, roi);
      }
  }
  cv::putText(img, names_[team] + ": where its robots played", {10, img.rows - 8},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return img;
}

cv::Mat FieldRenderer::snapshot() const {
  cv::Mat out(height_ + height_ / 2, width_, CV_8UC3, cv::Scalar(30, 30, 30));
  if (!frame_.empty()) frame_.copyTo(out(cv::Rect(0, 0, width_, height_)));
  heatmap(0).copyTo(out(cv::Rect(0, height_, width_ / 2, height_ / 2)));
  heatmap(1).copyTo(out(cv::Rect(width_ / 2, height_, width_ / 2, height_ / 2)));
  return out;
}

}  // namespace libero::cli
