// Where the globe view's camera goes (rviz/globe.rviz: a first-person camera at the origin of
// the frame the visualizer publishes as ~globe_view_frame, looking along its x axis with z up
// in the picture). At 1e-6 a ship's track is centimetres on a 6.4 m globe: a fixed camera
// shows either the Earth or the track, so the visualizer moves the camera. It looks north,
// down at the track from the south, far enough back that the whole track (or a disc around
// the vehicle, when following it) fits the picture, and tipped so that the Earth's horizon
// (the limb of the globe, with space above) stays in the upper part of the picture. Pure
// geometry (Eigen), in globe units and globe axes (Earth-fixed).
#pragma once

#include <vector>

#include "free_azimuth_ins/math/rotation.h"

namespace fai {
namespace ros_io {

struct GlobeCameraSpec {
  double half_fov = 0.3927;   // rad: half the camera's vertical field of view (rviz's 0.785398)
  double aspect = 1.25;       // the least width/height of the picture assumed (landscape)
  double fill = 0.75;         // the points stay within this fraction of each half of the picture
  double horizon = 0.6;       // the horizon this fraction of the way from the centre to the top
  double min_pitch = 0.1745;  // rad below the horizontal: 10 deg, so the track is not edge-on
  double max_pitch = 1.3963;  // 80 deg
};

struct GlobeCamera {
  Vector3d eye = Vector3d::Zero();                // globe units
  Matrix3d C_viewToGlobe = Matrix3d::Identity();  // columns: view direction, left, up
  Vector3d centre = Vector3d::UnitZ();            // unit Up of the point it looks at
  double distance = 0.0;  // from the eye to that point (globe units): sets the markers' sizes
  double pitch = 0.0;     // rad below the local horizontal at the centre
};

// Frames unit Up vectors `ups` (not empty) on a globe of `radius`: their bounding box in the
// local level at their mean, at least `min_half_extent` (globe units) each side of its centre.
GlobeCamera frameOnGlobe(const std::vector<Vector3d>& ups, double radius, double min_half_extent,
                         const GlobeCameraSpec& spec = {});

// The whole globe, seen from above the unit Up `towards`, north up (before any position).
GlobeCamera wholeGlobe(const Vector3d& towards, double radius, const GlobeCameraSpec& spec = {});

}  // namespace ros_io
}  // namespace fai
