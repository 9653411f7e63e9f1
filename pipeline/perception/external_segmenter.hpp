#pragma once
// The `external` back-end: the user's own model as its own process, as a robot deploys it (the
// segmenter is its own ROS node). The harness starts the command the params file names and talks
// to it over its stdin/stdout in the protocol of docs/segmenter-protocol.md
// (segmenter_protocol.hpp); reference clients are in tools/segmenters/.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob {
class ChildProcess;
}

namespace ob::perception {

//! The child failed during a run: it could not be started, exited, timed out, sent malformed
//! data, the wrong frame or size, or an ERROR. A run failure (the run becomes an `error`
//! record), not bad input: validation at load time throws UserError instead. One line naming
//! the segmenter's command and what happened, and the child's last stderr line when it had one.
class SegmenterProcessError : public std::runtime_error {
 public:
  explicit SegmenterProcessError(const std::string& message) : std::runtime_error(message) {}
};

//! The `external` sub-section of the perception params.
struct ExternalParams {
  //! argv of the child. command[0]: a path (relative ones resolve against `working_dir`) or a
  //! bare name found on PATH; fromYaml() stores it resolved (absolute, or the bare name).
  std::vector<std::string> command;
  //! Files the model is made of (weights, configs), resolved like command[0]; their SHA-256
  //! goes into identity(). Not passed to the child: name them in `command` too.
  std::vector<std::string> model_files;
  //! The child's working directory: the folder of the file that set `command` (the params file,
  //! or a scenario overriding it in `pipeline:`), so the command's relative arguments
  //! ("my_seg.py", "best.pt") mean what they mean beside that file. "" = ours.
  std::string working_dir;
  //! Per frame: FRAME written and its RESULT read within this [s]; > 0.
  double timeout = 5.0;
  //! From start to READY (the child loads its model then) [s]; > 0.
  double startup_timeout = 30.0;
  //! Simulated processing delay handed on in Segmentation::latency [s]; >= 0 (the paper's
  //! yolov8n: 0.0329). Deterministic, unlike the measured wall time (stats()).
  double latency = 0.0;
  //! Send depth (32FC1 [m]) with each frame when the pipeline has it.
  bool send_depth = false;
  //! Smallest instance made from a class-image reply [px]; >= 1.
  int min_instance_area = 1;
  //! The run's seed, sent in HELLO (the runner sets it, as the oracle's).
  std::uint64_t seed = 0;

  //! UserError naming the field for an empty command or a value out of range (no file checks).
  void validate() const;
  //! Reads the keys above from `p`. Relative paths resolve against the folder of the file that
  //! set the key (p.fileOf(); `base_dir` for keys of `p`'s own file). Types and ranges are always
  //! checked; with `check_files` also that command[0] is an executable file (or on PATH) and
  //! every model file a regular file: `FILE:LINE: KEY: expected ...`.
  static ExternalParams fromYaml(const YamlParams& p, const std::string& base_dir, bool check_files);
};

//! SHA-256 of every model file, as "path sha256:HEX" in the order given. UserError for a file
//! that cannot be read.
std::vector<std::string> modelFileHashes(const ExternalParams& params);
//! One line that says which external segmenter this is: the command (command[0] by its file name
//! alone, so the same program installed elsewhere is the same segmenter), then each model file's
//! name and SHA-256 (`external: python3 my_seg.py --weights best.pt; best.pt sha256:1f2e...`).
//! For the suite identity and the report. Reads the model files (UserError if one is gone).
std::string externalSegmenterIdentity(const ExternalParams& params);

//! Wall time per frame [s]: from encoding the FRAME to the Segmentation built (the child's
//! time included), the handshake apart.
struct ExternalSegmenterStats {
  std::uint64_t frames = 0;
  double total_s = 0.0;
  double max_s = 0.0;
  //! The part of total_s spent turning the reply into the other form (class image ->
  //! instances by connected components, or instances -> class image), in this process.
  double convert_s = 0.0;
  double startup_s = 0.0;  // spawn to READY
  double mean_s() const { return frames > 0 ? total_s / static_cast<double>(frames) : 0.0; }
};

//! The `external` back-end. The child is started at the first segment() call: the handshake
//! needs the image size (and the camera intrinsics, from setCameraInfo() when called before).
//! Every frame must have that size. A class-image reply becomes instances through
//! instancesFromClassImage() (score 1, there being none); an instance reply becomes the class
//! image through composeClassImage(). After a failure every later segment() throws the same
//! error: the child is not restarted. The destructor sends BYE, closes stdin, waits briefly for
//! exit 0, then SIGTERM / SIGKILL, and reaps the child.
class ExternalSegmenter : public Segmenter {
 public:
  //! `on_stderr_line` receives the child's stderr lines (the runner's log); may be empty.
  explicit ExternalSegmenter(ExternalParams params,
                             std::function<void(const std::string&)> on_stderr_line = {});
  ~ExternalSegmenter() override;

  std::string name() const override { return "external"; }
  bool usesDepth() const override { return params_.send_depth; }
  void setCameraInfo(const msgs::CameraInfo& info) override;
  Segmentation segment(const SegmenterInput& input) override;

  const ExternalParams& params() const { return params_; }
  const ExternalSegmenterStats& stats() const { return stats_; }
  //! What the child said in READY (empty before the first frame).
  const std::string& childName() const { return child_name_; }
  const std::string& replyForm() const { return reply_form_; }
  //! The model's classes as READY mapped them ("grass=traversable, trunk=obstacle"), "" if it
  //! named none.
  const std::string& childClasses() const { return child_classes_; }
  //! Where the child's stderr lines go (the runner's log); call before the first frame. Lines
  //! are delivered on the thread that calls segment() (or the destructor, for the last ones),
  //! so the callback must outlive the segmenter.
  void setStderrCallback(std::function<void(const std::string&)> on_stderr_line) {
    on_stderr_line_ = std::move(on_stderr_line);
  }
  //! The child's pid; -1 before the first frame. After a failure, the pid it had (reaped).
  int childPid() const;
  //! The child's last stderr line ("" if none).
  std::string lastStderrLine() const;

 private:
  void start(std::uint32_t width, std::uint32_t height);
  [[noreturn]] void fail(const std::string& what);
  using TimePoint = std::chrono::steady_clock::time_point;
  //! Writes one message before `deadline` (`timeout_s`, the budget, is for the message only).
  void send(std::uint16_t type, const std::uint8_t* payload, std::size_t n, const std::string& what,
            TimePoint deadline, double timeout_s);
  //! Reads one message before `deadline`; its type, and its payload in `payload_`.
  std::uint16_t receive(const std::string& what, TimePoint deadline, double timeout_s,
                        std::uint32_t max_length);
  std::string commandText() const;

  ExternalParams params_;
  std::function<void(const std::string&)> on_stderr_line_;
  std::unique_ptr<ChildProcess> child_;
  std::optional<msgs::CameraInfo> camera_info_;
  std::optional<SegmenterProcessError> failure_;
  std::uint32_t width_ = 0, height_ = 0;
  std::uint64_t next_seq_ = 0;
  std::string child_name_, reply_form_, child_classes_;
  std::vector<std::uint8_t> frame_, payload_;
  ExternalSegmenterStats stats_;
};

}  // namespace ob::perception
