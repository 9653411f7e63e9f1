#pragma once
// What the yolov8-onnx back-end needs to know about an ONNX file before OpenCV loads it: the
// input's name and shape (the letterbox size comes from the model, not from a setting), the
// opset, and the metadata Ultralytics stores (names, imgsz, stride, task). A minimal reader of
// the protobuf wire format for those few fields of onnx.proto's ModelProto; everything else
// (weights included) is skipped.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ob::perception {

struct OnnxModelInfo {
  std::int64_t ir_version = 0;
  std::int64_t opset = 0;  // of the default ("" / "ai.onnx") domain
  std::string producer;
  std::string input_name;
  std::vector<std::int64_t> input_shape;  // -1 for a symbolic (dynamic) dimension
  std::vector<std::string> output_names;
  std::map<std::string, std::string> metadata;  // metadata_props
};

//! Parses the ONNX bytes; throws UserError naming `file` when they are not an ONNX model.
OnnxModelInfo readOnnxModelInfo(const std::string& bytes, const std::string& file);

//! Ultralytics' `names` metadata ("{0: 'obstacle', 1: 'traversable'}") as id -> name; empty when
//! it cannot be parsed.
std::map<int, std::string> parseUltralyticsNames(const std::string& names);

}  // namespace ob::perception
