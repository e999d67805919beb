#pragma once
// Pictures of a match: video frames (field, robots coloured by team with role letter and
// active skill, the ball and its recent track, score and clock) and a final snapshot with heat
// maps of where each team's robots were.
#include <libero/platform.hpp>

#include <opencv2/core.hpp>

#include <deque>
#include <string>
#include <vector>

namespace libero::cli {

struct RobotLabel {
  int team = 0, number = 1;
  std::string role;      // "Striker": drawn as its first letter
  std::string activity;  // the active skill or state, drawn small beside the robot
};

class FieldRenderer {
 public:
  explicit FieldRenderer(int widthPx = 1024);
  cv::Size frameSize() const { return {width_, height_}; }
  // Draws one frame; also remembers the ball track and the positions for the heat maps.
  const cv::Mat& frame(const FieldView& view, const std::vector<RobotLabel>& labels,
                       const std::string& teamNames0, const std::string& teamNames1);
  // The last frame above the two teams' heat maps.
  cv::Mat snapshot() const;

 private:
  // Where the field sits in an image: pixels per metre and the image centre.
  struct View {
    double scale;
    cv::Point2d centre;
    cv::Point px(double x, double y) const;
  };
  void drawField(cv::Mat& img, const FieldView& v, const View& at) const;
  void drawRobots(cv::Mat& img, const FieldView& v, const std::vector<RobotLabel>& labels) const;
  void drawBanner(cv::Mat& img, const FieldView& v, const std::string& t0,
                  const std::string& t1) const;
  cv::Mat heatmap(int team) const;

  cv::Point px(double x, double y) const { return main_.px(x, y); }

  int width_, height_, margin_;
  double scale_ = 1;
  View main_{1, {0, 0}};
  cv::Mat frame_;
  std::deque<cv::Point2d> ballTrack_;
  std::vector<cv::Mat> heat_;  // per team, CV_32F grid over the field
  FieldView last_;
  std::string names_[2];
};

}  // namespace libero::cli
