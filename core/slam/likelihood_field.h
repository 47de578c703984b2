#pragma once
// A smooth scan-matching likelihood on a local lattice: each hit spreads exp(-d²/2σ²) around it (max-combined).
// Loop closure renders one from old keyframes and matches the current scans against it; unlike the tinySLAM map
// it holds no free-space information, only "how close to some wall seen before".
#include <utility>
#include <vector>

#include "core/common/pose2d.h"
#include "core/slam/scan_points.h"

namespace slamr {

class LikelihoodField {
 public:
  // Covers [min_x_m, max_x_m] × [min_y_m, max_y_m]; all values start at 0. `storage` lends its capacity (see
  // loop_search_scratch.h); its contents are discarded.
  LikelihoodField(double resolution_m, double min_x_m, double min_y_m, double max_x_m, double max_y_m,
                  std::vector<float> storage = {});

  int width() const { return m_width; }
  int height() const { return m_height; }
  double resolution_m() const { return m_resolution_m; }
  double originX_m() const { return m_origin_x_m; }
  double originY_m() const { return m_origin_y_m; }
  double cellX(double x_m) const { return (x_m - m_origin_x_m) / m_resolution_m; }
  double cellY(double y_m) const { return (y_m - m_origin_y_m) / m_resolution_m; }

  float at(int col, int row) const {
    return col < 0 || row < 0 || col >= m_width || row >= m_height ? 0.0f : m_values[index(col, row)];
  }
  const std::vector<float>& values() const { return m_values; }
  // Hands the buffer back for the next field to reuse; the field is empty afterwards.
  std::vector<float> releaseStorage() { return std::move(m_values); }

  // Adds the hits of one scan taken at robot_pose, spread with a Gaussian of sigma_m.
  void addPoints(const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot, double sigma_m);

  // Bilinear value and gradient (per metre) at a world point; 0 outside.
  double sample(double x_m, double y_m, double& d_dx, double& d_dy) const;
  // Mean value under the hits placed at robot_pose (1 = every hit on a wall seen before).
  double score(const Pose2D& robot_pose, const std::vector<Point2f>& hits_robot) const;

 private:
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(m_width) + static_cast<std::size_t>(col);
  }

  double m_resolution_m;
  double m_origin_x_m;
  double m_origin_y_m;
  int m_width;
  int m_height;
  std::vector<float> m_values;
};

// Gauss-Newton on sum (1 - field)²: the sub-cell polish after the discrete branch-and-bound search.
Pose2D refineOnField(const LikelihoodField& field, const std::vector<Point2f>& hits_robot, const Pose2D& start,
                     int iterations);

}  // namespace slamr
