#include "pipeline/perception/yolo_segmenter.hpp"

#include <algorithm>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {
namespace {

constexpr bool kOpenCvParsesUltralytics = CV_VERSION_MAJOR > 4 ||
                                          (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7);

//! OpenCV's multi-line error text ("> " quoted lines of nested errors) as one line.
std::string oneLine(const std::string& s) {
  std::string out;
  bool space = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool line_start = i == 0 || s[i - 1] == '\n';
    if (c == '>' && line_start) continue;
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

std::string shapeString(const std::vector<std::int64_t>& shape) {
  std::ostringstream ss;
  ss << "[";
  for (std::size_t i = 0; i < shape.size(); ++i)
    ss << (i ? ", " : "") << (shape[i] < 0 ? std::string("?") : std::to_string(shape[i]));
  ss << "]";
  return ss.str();
}

std::string matShape(const cv::Mat& m) {
  std::vector<std::int64_t> s;
  for (int d = 0; d < m.dims; ++d) s.push_back(m.size[d]);
  return shapeString(s);
}

//! Silences OpenCV's own error log while a model is read (our error says it in one line).
class QuietOpenCv {
 public:
  QuietOpenCv() : previous_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {}
  ~QuietOpenCv() { cv::utils::logging::setLogLevel(previous_); }

 private:
  cv::utils::logging::LogLevel previous_;
};

}  // namespace

std::string openCvVersion() { return CV_VERSION; }
bool openCvParsesUltralyticsExports() { return kOpenCvParsesUltralytics; }

struct YoloSegmenter::Net {
  cv::dnn::Net net;
  std::vector<std::string> output_names;
};

void YoloParams::validate() const {
  if (!(decode.confidence >= 0.0F && decode.confidence <= 1.0F))
    throw UserError("yolov8-onnx: confidence: expected 0..1, got " + std::to_string(decode.confidence));
  if (!(decode.iou >= 0.0F && decode.iou <= 1.0F))
    throw UserError("yolov8-onnx: iou: expected 0..1, got " + std::to_string(decode.iou));
  if (decode.max_det < 1)
    throw UserError("yolov8-onnx: max_det: expected >= 1, got " + std::to_string(decode.max_det));
}

YoloParams YoloParams::fromYaml(const YamlParams& p) {
  YoloParams y;
  y.decode.confidence = p.getInRange("confidence", y.decode.confidence, 0.0F, 1.0F);
  y.decode.iou = p.getInRange("iou", y.decode.iou, 0.0F, 1.0F);
  y.decode.max_det = p.getInRange("max_det", y.decode.max_det, 1, 100000);
  y.traversable_classes = p.getList<int>("traversable_classes", {});
  y.obstacle_classes = p.getList<int>("obstacle_classes", {});
  p.rejectUnknownKeys();
  return y;
}

YoloSegmenter::YoloSegmenter(const YoloParams& params) : net_(std::make_unique<Net>()), params_(params) {
  params_.validate();
  const std::string& path = params_.model;
  if (path.empty())
    throw UserError("yolov8-onnx: expected a model file (model: path/to/model.onnx), got none");
  const std::string bytes = readFile(path);
  info_ = readOnnxModelInfo(bytes, path);
  if (info_.input_shape.size() != 4 || info_.input_shape[0] != 1 || info_.input_shape[1] != 3 ||
      info_.input_shape[2] <= 0 || info_.input_shape[3] <= 0) {
    throw UserError(path + ": input '" + info_.input_name + "': expected a static shape [1, 3, H, W], got " +
                    shapeString(info_.input_shape) + " (export with dynamic=False)");
  }
  input_height_ = static_cast<int>(info_.input_shape[2]);
  input_width_ = static_cast<int>(info_.input_shape[3]);

  // Which model classes are traversable or obstacles: the parameters, else the names metadata,
  // else the paper's ids.
  const auto names = parseUltralyticsNames(info_.metadata.count("names") ? info_.metadata.at("names") : "");
  std::vector<int> trav = params_.traversable_classes, obst = params_.obstacle_classes;
  if (trav.empty() && obst.empty()) {
    for (const auto& [id, name] : names) {
      if (name == "traversable") trav.push_back(id);
      if (name == "obstacle") obst.push_back(id);
    }
    if (trav.empty() && obst.empty()) {
      trav = {1};
      obst = {0};
    }
  }
  const int max_id = std::max(trav.empty() ? 0 : *std::max_element(trav.begin(), trav.end()),
                              obst.empty() ? 0 : *std::max_element(obst.begin(), obst.end()));
  class_of_id_.assign(static_cast<std::size_t>(max_id + 1), msgs::SegClass::kBackground);
  for (int id : obst)
    if (id >= 0) class_of_id_[static_cast<std::size_t>(id)] = msgs::SegClass::kObstacle;
  for (int id : trav)
    if (id >= 0) class_of_id_[static_cast<std::size_t>(id)] = msgs::SegClass::kTraversable;

  try {
    QuietOpenCv quiet;
    net_->net = cv::dnn::readNetFromONNX(bytes.data(), bytes.size());
#if CV_VERSION_MAJOR > 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7)
    // 4.7.0 crashes in Winograd convolutions on CPUs with AVX but no AVX2.
    net_->net.enableWinograd(false);
#endif
    net_->output_names = net_->net.getUnconnectedOutLayersNames();
  } catch (const cv::Exception& e) {
    if (!kOpenCvParsesUltralytics) {
      throw UserError(
          path + ": OpenCV " CV_VERSION " cannot load this ONNX model (" + oneLine(e.err) +
          "); real Ultralytics YOLOv8 exports need OpenCV >= 4.7.0 (export with opset=12, static shapes)");
    }
    throw UserError(path + ": OpenCV " CV_VERSION " cannot load this ONNX model: " + oneLine(e.err));
  }
  if (net_->output_names.size() != 2)
    throw UserError(path +
                    ": expected a YOLOv8-seg model with two outputs (output0 detections, output1 mask "
                    "prototypes), got " +
                    std::to_string(net_->output_names.size()));
}

YoloSegmenter::~YoloSegmenter() = default;

Segmentation YoloSegmenter::segment(const SegmenterInput& input) {
  checkSegmenterInput(input, "yolov8-onnx segmenter");
  const msgs::Image& rgb = *input.rgb;
  const Letterbox lb = computeLetterbox(static_cast<int>(rgb.width), static_cast<int>(rgb.height),
                                        input_width_, input_height_);
  // Letterbox: resize (bilinear) and pad with grey 114, in RGB order.
  cv::Mat image = toCvMat(rgb);
  if (rgb.encoding == msgs::encodings::kBgr8) {
    cv::Mat converted;
    cv::cvtColor(image, converted, cv::COLOR_BGR2RGB);
    image = converted;
  }
  cv::Mat resized = image;
  if (lb.resized_width != image.cols || lb.resized_height != image.rows)
    cv::resize(image, resized, cv::Size(lb.resized_width, lb.resized_height), 0, 0, cv::INTER_LINEAR);
  cv::Mat padded;
  cv::copyMakeBorder(resized, padded, lb.pad_top, lb.pad_bottom, lb.pad_left, lb.pad_right,
                     cv::BORDER_CONSTANT, cv::Scalar(114, 114, 114));
  const cv::Mat blob =
      cv::dnn::blobFromImage(padded, 1.0 / 255.0, cv::Size(), cv::Scalar(), false, false, CV_32F);

  std::vector<cv::Mat> outputs;
  try {
    net_->net.setInput(blob);
    net_->net.forward(outputs, net_->output_names);
  } catch (const cv::Exception& e) {
    throw UserError(params_.model + ": OpenCV " CV_VERSION " cannot run this model: " + oneLine(e.err));
  }
  // Which output is which, by rank: [1, C, N] detections and [1, nm, mh, mw] prototypes.
  const cv::Mat* out0 = nullptr;
  const cv::Mat* out1 = nullptr;
  for (const auto& o : outputs) {
    if (o.dims == 3) out0 = &o;
    if (o.dims == 4) out1 = &o;
  }
  const std::string expected = "expected YOLOv8-seg outputs [1, 4 + nc + nm, N] and [1, nm, H/4, W/4]";
  if (out0 == nullptr || out1 == nullptr)
    throw UserError(params_.model + ": " + expected + ", got " + matShape(outputs.at(0)) + " and " +
                    matShape(outputs.at(1)));
  const int rows = out0->size[1], anchors = out0->size[2];
  const int nm = out1->size[1], mh = out1->size[2], mw = out1->size[3];
  if (out0->size[0] != 1 || out1->size[0] != 1 || rows - 4 - nm < 1)
    throw UserError(params_.model + ": " + expected + ", got " + matShape(*out0) + " and " + matShape(*out1));

  last_detections_ = decodeYoloDetections(out0->ptr<float>(), rows, anchors, nm, lb, params_.decode);
  last_prototypes_.nm = nm;
  last_prototypes_.mh = mh;
  last_prototypes_.mw = mw;
  last_prototypes_.data.assign(out1->ptr<float>(),
                               out1->ptr<float>() + static_cast<std::size_t>(nm) * mh * mw);
  Segmentation seg;
  seg.header = rgb.header;
  seg.instances = yoloInstances(last_detections_, out1->ptr<float>(), nm, mh, mw, lb, class_of_id_);
  seg.classes = composeClassImage(rgb.width, rgb.height, seg.instances);
  seg.classes.header = rgb.header;
  return seg;
}

}  // namespace ob::perception
