#include "pipeline/perception/segmenter_factory.hpp"

#include <filesystem>

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "pipeline/perception/forest_segmenter.hpp"

namespace ob::perception {

const std::vector<std::string>& segmenterBackends() {
  static const std::vector<std::string> names = {"oracle", "forest", "yolov8-onnx", "external"};
  return names;
}

SegmenterConfig SegmenterConfig::fromParams(const YamlParams& p, const std::string& base_dir,
                                            const std::string& backend) {
  SegmenterConfig c;
  c.backend = p.getChoice("segmenter", c.backend, segmenterBackends());
  if (!backend.empty()) c.backend = backend;
  const std::string model = p.get<std::string>("model", "");
  if (!model.empty()) {
    const std::filesystem::path m(model);
    c.model = m.is_absolute() || base_dir.empty() ? model : (std::filesystem::path(base_dir) / m).string();
  }
  c.oracle = OracleParams::fromYaml(p.child("oracle"));
  c.yolo = YoloParams::fromYaml(p.child("yolov8_onnx"));
  c.external = ExternalParams::fromYaml(p.child("external"), base_dir, c.backend == "external");
  const YamlParams forest = p.child("forest");
  c.forest_min_instance_area = forest.getInRange("min_instance_area", c.forest_min_instance_area, 1, 1 << 24);
  forest.rejectUnknownKeys();
  if ((c.backend == "forest" || c.backend == "yolov8-onnx") && c.model.empty())
    p.fail("model", "a model file for the '" + c.backend + "' segmenter");
  return c;
}

std::string segmenterIdentity(const SegmenterConfig& config) {
  if (config.backend == "external") return externalSegmenterIdentity(config.external);
  if (config.model.empty() || config.backend == "oracle") return config.backend;
  return config.backend + ": " + std::filesystem::path(config.model).filename().string() +
         " sha256:" + sha256OfFile(config.model);
}

std::unique_ptr<Segmenter> makeSegmenter(const SegmenterConfig& config) {
  if (config.backend == "oracle") return std::make_unique<OracleSegmenter>(config.oracle);
  if (config.backend == "forest") {
    if (config.model.empty()) throw UserError("forest segmenter: expected a model file (--model), got none");
    return ForestSegmenter::fromFile(config.model, config.forest_min_instance_area);
  }
  if (config.backend == "yolov8-onnx") {
    YoloParams yolo = config.yolo;
    yolo.model = config.model;
    return std::make_unique<YoloSegmenter>(yolo);
  }
  if (config.backend == "external") return std::make_unique<ExternalSegmenter>(config.external);
  std::string known;
  for (const auto& n : segmenterBackends()) known += (known.empty() ? "" : ", ") + n;
  throw UserError("segmenter: expected one of " + known + ", got '" + config.backend + "'");
}

}  // namespace ob::perception
