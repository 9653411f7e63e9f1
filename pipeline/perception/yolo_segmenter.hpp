#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/perception/onnx_model_info.hpp"
#include "pipeline/perception/segmentation.hpp"
#include "pipeline/perception/yolo_decode.hpp"

namespace ob::perception {

//! The OpenCV version this build uses ("4.6.0").
std::string openCvVersion();
//! False for OpenCV < 4.7, whose ONNX importer rejects real Ultralytics YOLOv8 exports.
bool openCvParsesUltralyticsExports();

struct YoloParams {
  std::string model;  // path of the .onnx file
  YoloDecodeParams decode;
  //! Model classes that are traversable / obstacles. Empty: from the model's `names` metadata
  //! ("traversable", "obstacle"), else the paper's ids (1 traversable, 0 obstacle).
  std::vector<int> traversable_classes;
  std::vector<int> obstacle_classes;

  void validate() const;
  //! Keys: confidence, iou, max_det, traversable_classes, obstacle_classes (the model path is
  //! read by the caller, relative to the params file).
  static YoloParams fromYaml(const YamlParams& p);
};

//! The `yolov8-onnx` back-end: an Ultralytics YOLOv8-seg export run through OpenCV DNN,
//! letterboxed to the model's own input size, decoded as yolo_decode.hpp describes.
class YoloSegmenter : public Segmenter {
 public:
  //! Loads the model. UserError when the file is missing, not ONNX, has dynamic input shapes, is
  //! not a YOLOv8-seg model, or cannot be run by this OpenCV (4.5/4.6 reject real Ultralytics
  //! exports: the message says that OpenCV >= 4.7 is needed).
  explicit YoloSegmenter(const YoloParams& params);
  ~YoloSegmenter() override;

  std::string name() const override { return "yolov8-onnx"; }
  Segmentation segment(const SegmenterInput& input) override;

  //! The raw decode of the last frame (before class mapping), for tests and debugging.
  const std::vector<YoloDetection>& lastDetections() const { return last_detections_; }
  //! The last frame's mask prototypes (output1), nm x mh x mw.
  struct Prototypes {
    int nm = 0, mh = 0, mw = 0;
    std::vector<float> data;
  };
  const Prototypes& lastPrototypes() const { return last_prototypes_; }
  int inputWidth() const { return input_width_; }
  int inputHeight() const { return input_height_; }
  const OnnxModelInfo& modelInfo() const { return info_; }

 private:
  struct Net;  // cv::dnn::Net, kept out of this header
  std::unique_ptr<Net> net_;
  YoloParams params_;
  OnnxModelInfo info_;
  int input_width_ = 0;
  int input_height_ = 0;
  std::vector<msgs::SegClass> class_of_id_;
  std::vector<YoloDetection> last_detections_;
  Prototypes last_prototypes_;
};

}  // namespace ob::perception
