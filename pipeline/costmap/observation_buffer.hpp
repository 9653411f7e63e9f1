#pragma once

#include <functional>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/lazy.hpp"
#include "msgs/point_cloud.hpp"
#include "msgs/time.hpp"

namespace ob::costmap {

//! The message type of an observation source (`data_type`).
enum class SourceDataType { LaserScan, PointCloud2 };

//! One entry of a layer's `observation_sources` — the per-source parameters of Nav2's
//! ObstacleLayer, with its defaults. Ranges are distances from the sensor origin.
struct ObservationSourceConfig {
  std::string name;   // the source's name in `observation_sources`
  std::string topic;  // normalised (no leading '/'); default: the source name
  SourceDataType data_type = SourceDataType::LaserScan;
  double observation_persistence = 0.0;  // [s] keep observations this long; 0 = only the latest
  double expected_update_rate = 0.0;     // [s] max time between messages before the layer is
                                         // not current; 0 = never stale (Nav2: a period, not a rate)
  double min_obstacle_height = 0.0;      // [m], global frame: points below are dropped on arrival
  double max_obstacle_height = 0.0;      // [m], global frame: points above are dropped on arrival.
                                         // Nav2's default 0.0 keeps only points at z = 0; set it.
  bool inf_is_valid = false;             // LaserScan: +inf means "free up to range_max"
  bool marking = true;
  bool clearing = false;
  double obstacle_max_range = 2.5;  // [m]
  double obstacle_min_range = 0.0;  // [m]
  double raytrace_max_range = 3.0;  // [m]
  double raytrace_min_range = 0.0;  // [m]

  //! Reads source `source_name` from a layer's parameters (`layer.<source_name>.*`); absent keys
  //! take their value from `defaults` (Nav2's unless a layer has its own). Wrong types, negative
  //! times or ranges and an unknown data_type are UserErrors naming file, line and key.
  static ObservationSourceConfig fromParams(const ob::YamlParams& layer_params,
                                            const std::string& source_name,
                                            const ObservationSourceConfig& defaults);
  //! The same with Nav2's defaults.
  static ObservationSourceConfig fromParams(const ob::YamlParams& layer_params,
                                            const std::string& source_name);
  //! Throws UserError naming the field when a value is out of range (for configs built in code).
  void validate() const;
};

//! Reads `key` ("a b c": source names, space-separated as in Nav2's observation_sources) and each
//! source's section.
std::vector<ObservationSourceConfig> readObservationSources(const ob::YamlParams& layer_params,
                                                            const std::string& key = "observation_sources",
                                                            const ObservationSourceConfig& defaults = {});

//! A buffered observation: a cloud in the global frame and where it was seen from
//! (nav2_costmap_2d::Observation).
struct Observation {
  msgs::Point origin;                                       // [m], sensor origin, global frame
  std::shared_ptr<const std::vector<msgs::Point32>> cloud;  // [m], global frame, finite points
  msgs::Time stamp;
  double obstacle_max_range = 2.5;  // [m]
  double obstacle_min_range = 0.0;  // [m]
  double raytrace_max_range = 3.0;  // [m]
  double raytrace_min_range = 0.0;  // [m]
};

//! The observations of one source over its persistence window —
//! nav2_costmap_2d::ObservationBuffer. Clouds arrive in the global frame (the caller transformed
//! them); points outside [min_obstacle_height, max_obstacle_height] and non-finite points are
//! dropped, as Nav2 drops them on arrival; here that happens when an update first reads the
//! observation, with the same result. Time is the simulation time: a message counts as received
//! at its stamp.
//!
//! A lazy message (msgs::Lazy, the simulator's LiDARs) arrives by its header: it is buffered,
//! counts as received and is purged like any other, and is made, projected and filtered only
//! when getObservations() first hands it out. One purged unread (with observation_persistence 0,
//! every message but the newest at an update) is never made. The observations handed out are
//! the same as if every message had been made on arrival.
class ObservationBuffer {
 public:
  explicit ObservationBuffer(ObservationSourceConfig config);

  //! Buffers a cloud (global frame) seen from `origin`; stamp = cloud.header.stamp.
  void bufferCloud(const msgs::Lazy<msgs::PointCloud>& cloud_in_global, const msgs::Point& origin);
  //! Buffers a scan, projected into the global frame with `laser_in_global` (the laser frame's
  //! pose at the scan's stamp; laser_geometry semantics, this source's inf_is_valid), seen from
  //! the laser's origin; stamp = scan.header.stamp.
  void bufferScan(const msgs::Lazy<msgs::LaserScan>& scan, const msgs::TransformStamped& laser_in_global);

  //! Appends the observations still within the persistence window at `now` (making the lazy
  //! ones among them).
  void getObservations(msgs::Time now, std::vector<Observation>& observations);
  //! False when expected_update_rate > 0 and no message arrived within it before `now`.
  bool isCurrent(msgs::Time now);
  //! Treats `now` as the last update (Nav2 does this on activation and on reset).
  void resetLastUpdated(msgs::Time now) { last_updated_ = now; }

  const ObservationSourceConfig& config() const { return config_; }

 private:
  //! An observation, and until its cloud is made (Observation::cloud null) what makes it: the
  //! message's points in the global frame, within the height band.
  struct Entry {
    Observation observation;
    std::function<std::shared_ptr<const std::vector<msgs::Point32>>()> make_cloud;
  };
  void buffer(std::function<std::shared_ptr<const std::vector<msgs::Point32>>()> make_cloud,
              const msgs::Point& origin, msgs::Time stamp);
  void purgeStaleObservations(msgs::Time now);

  ObservationSourceConfig config_;
  std::list<Entry> observation_list_;       // newest first
  std::optional<msgs::Time> last_updated_;  // unset until the first message or query
  bool warned_stale_ = false;
};

//! The buffers whose source listens on `topic` for messages of `type`. A source on that topic
//! with another data_type is left out with a warning (a ROS subscription would not connect).
std::vector<ObservationBuffer*> buffersFor(const std::vector<std::unique_ptr<ObservationBuffer>>& buffers,
                                           const std::string& topic, SourceDataType type,
                                           const std::string& log_prefix);

}  // namespace ob::costmap
