#pragma once
// Landmarks (R): RFID tags (core/slam/rfid_landmarks.h) and their returns as pose-graph constraints.

namespace slamr {

struct TagOptions {
  bool use_tags = true;
  double rfid_read_range_m = 0.12;       // the reader's maximum read range (ID-12LA with an ISO card)
  double rfid_mean_read_range_m = 0.10;  // where a tag typically is when first read: near the edge of the field
  double rfid_mount_x_m = 0.0;           // reader antenna in the robot frame: on the right side, facing out
  double rfid_mount_y_m = -0.25;
  double rfid_mount_heading_rad = -1.5707963267948966;
  double rfid_read_sigma_m = 0.03;        // spread of the tag's position relative to the reader at a read
  double rfid_max_object_radius_m = 0.6;  // larger blobs are walls, not tagged objects
};

}  // namespace slamr
